#include "nashgrid/experiment/checkpoint_files.h"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <string>

#include "nashgrid/core/atomic_file.h"
#include "nashgrid/core/error.h"

namespace nashgrid {

namespace {

// Appends `text` to `path` and flushes it to disk before returning.
void append_durably(const std::filesystem::path& path, const std::string& text) {
  const int fd = ::open(path.c_str(), O_WRONLY | O_CREAT | O_CLOEXEC | O_APPEND, 0644);
  if (fd < 0) throw IoError(path.string() + ": cannot write the checkpoint history: " + std::strerror(errno));
  std::size_t done = 0;
  while (done < text.size()) {
    const ssize_t k = ::write(fd, text.data() + done, text.size() - done);
    if (k < 0 && errno == EINTR) continue;
    if (k <= 0) {
      const int e = errno;
      ::close(fd);
      throw IoError(path.string() + ": cannot write the checkpoint history: " + std::strerror(e));
    }
    done += static_cast<std::size_t>(k);
  }
  if (::fsync(fd) != 0 || ::close(fd) != 0)
    throw IoError(path.string() + ": cannot flush the checkpoint history: " + std::strerror(errno));
}

}  // namespace

CheckpointFiles::CheckpointFiles(std::filesystem::path dir)
    : state_(dir / "checkpoint.ckpt"), history_(dir / "checkpoint.history") {}

bool CheckpointFiles::exists() const { return std::filesystem::exists(state_); }

void CheckpointFiles::save(const TrainingRun& run) {
  // The first save of a run writes the whole history (atomically: a file left by another run
  // is replaced), later ones append what is new.
  if (started_)
    append_durably(history_, run.history_since(episodes_saved_, records_saved_));
  else
    write_file_atomically(history_, run.history_since(0, 0));
  started_ = true;
  episodes_saved_ = run.episodes_recorded();
  records_saved_ = run.metric_records();
  write_file_atomically(state_, run.checkpoint_state());
}

void CheckpointFiles::restore(TrainingRun& run) {
  if (!exists())
    throw InputError({state_.string(), 0, 0, "--resume"},
                     "no checkpoint here (was the run started with --checkpoint-every?)");
  std::string text = read_file(state_);
  if (std::filesystem::exists(history_)) text += read_file(history_, std::size_t{1} << 40);
  run.restore(text, state_.string());
  // From here on the history holds exactly the restored records, and saves append to it.
  write_file_atomically(history_, run.history_since(0, 0));
  started_ = true;
  episodes_saved_ = run.episodes_recorded();
  records_saved_ = run.metric_records();
}

void CheckpointFiles::remove() {
  std::error_code ec;
  std::filesystem::remove(state_, ec);
  std::filesystem::remove(history_, ec);
}

}  // namespace nashgrid
