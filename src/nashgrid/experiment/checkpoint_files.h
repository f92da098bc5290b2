// A training run's checkpoint on disk, in two files of its --out folder, so that checkpoints
// cost little against the work between two (issue 10, item 11):
//   checkpoint.ckpt     the run's state without its records (learner, counters, Rng; its size
//                       does not grow with the run), replaced atomically at every save;
//   checkpoint.history  the episode and metric records, appended: each save writes only the
//                       records since the previous one, then flushes them to disk.
// The history is appended before the state is replaced, so a kill at any moment leaves a
// state whose records are all in the history (records past it are dropped on resume).
#pragma once

#include <cstddef>
#include <filesystem>

#include "nashgrid/experiment/training.h"

namespace nashgrid {

class CheckpointFiles {
 public:
  explicit CheckpointFiles(std::filesystem::path dir);
  const std::filesystem::path& state_path() const { return state_; }
  bool exists() const;
  // Saves the run (see above). The first save of a fresh run starts a new history.
  void save(const TrainingRun& run);
  // Restores the run from the two files (InputError naming the file if absent or damaged),
  // then rewrites the history with exactly the restored records.
  void restore(TrainingRun& run);
  // Removes both files (the run is complete).
  void remove();

 private:
  std::filesystem::path state_, history_;
  bool started_ = false;
  std::size_t episodes_saved_ = 0, records_saved_ = 0;
};

}  // namespace nashgrid
