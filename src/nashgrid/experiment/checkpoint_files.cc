#include "nashgrid/experiment/checkpoint_files.h"

#include <string>

#include "nashgrid/core/atomic_file.h"
#include "nashgrid/core/error.h"

namespace nashgrid {

CheckpointFiles::CheckpointFiles(std::filesystem::path dir)
    : state_(dir / "checkpoint.ckpt"), history_(dir / "checkpoint.history") {}

bool CheckpointFiles::exists() const { return std::filesystem::exists(state_); }

void CheckpointFiles::save(const TrainingRun& run) {
  // The first save of a run writes the whole history (atomically: a file left by another run
  // is replaced), later ones append what is new.
  if (started_)
    append_file_durably(history_, run.history_since(episodes_saved_, records_saved_));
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
  const std::size_t history_at = text.size();
  if (std::filesystem::exists(history_)) text += read_file(history_, std::size_t{1} << 40);
  run.restore(text, state_.string(), history_at, history_.string());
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
