#include "nashgrid/experiment/checkpoint_files.h"

#include <string>
#include <utility>

#include "nashgrid/core/atomic_file.h"
#include "nashgrid/core/error.h"

namespace nashgrid {

CheckpointFiles::CheckpointFiles(std::filesystem::path dir)
    : state_(dir / "checkpoint.ckpt"), history_(dir / "checkpoint.history") {}

CheckpointFiles::~CheckpointFiles() {
  if (writer_.joinable()) writer_.join();
}

bool CheckpointFiles::exists() const { return std::filesystem::exists(state_); }

void CheckpointFiles::wait() {
  if (writer_.joinable()) writer_.join();
  if (error_) std::rethrow_exception(std::exchange(error_, nullptr));
}

void CheckpointFiles::write(const std::string& history, bool fresh, const std::string& state) {
  // The first save of a run writes the whole history (atomically: a file left by another run
  // is replaced), later ones append what is new.
  if (fresh)
    write_file_atomically(history_, history);
  else
    append_file_durably(history_, history);
  write_file_atomically(state_, state);
}

void CheckpointFiles::save(const TrainingRun& run) {
  wait();
  const bool fresh = !started_;
  std::string history = run.history_since(fresh ? 0 : episodes_saved_, fresh ? 0 : records_saved_);
  started_ = true;
  episodes_saved_ = run.episodes_recorded();
  records_saved_ = run.metric_records();
  write(history, fresh, run.checkpoint_state());
}

void CheckpointFiles::save_in_background(const TrainingRun& run) {
  wait();
  const bool fresh = !started_;
  std::string history = run.history_since(fresh ? 0 : episodes_saved_, fresh ? 0 : records_saved_);
  std::string state = run.checkpoint_state();
  started_ = true;
  episodes_saved_ = run.episodes_recorded();
  records_saved_ = run.metric_records();
  writer_ = std::thread([this, history = std::move(history), state = std::move(state), fresh] {
    try {
      write(history, fresh, state);
    } catch (...) {
      error_ = std::current_exception();
    }
  });
}

void CheckpointFiles::restore(TrainingRun& run) {
  wait();
  if (!exists())
    throw InputError({state_.string(), 0, 0, "--resume"},
                     "no checkpoint here (was the run started with --checkpoint-every?)");
  std::string bytes = read_file(state_);
  const std::size_t history_at = bytes.size();
  if (std::filesystem::exists(history_)) bytes += read_file(history_, std::size_t{1} << 40);
  run.restore(bytes, state_.string(), history_at, history_.string());
  // From here on the history holds exactly the restored records, and saves append to it.
  write_file_atomically(history_, run.history_since(0, 0));
  started_ = true;
  episodes_saved_ = run.episodes_recorded();
  records_saved_ = run.metric_records();
}

void CheckpointFiles::remove() {
  wait();
  std::error_code ec;
  std::filesystem::remove(state_, ec);
  std::filesystem::remove(history_, ec);
}

}  // namespace nashgrid
