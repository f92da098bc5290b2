// A training run's checkpoint on disk, in two files of its --out folder, so that checkpoints
// cost little against the work between two (issue 10, item 11):
//   checkpoint.ckpt     the run's state without its records (learner, counters, Rng; its size
//                       does not grow with the run), replaced atomically at every save;
//   checkpoint.history  the episode and metric records, appended: each save writes only the
//                       records since the previous one, then flushes them to disk.
// Both are binary (learning/state_io.h: exact doubles, a versioned header and a checksum per
// block). The history is appended before the state is replaced, so a kill at any moment
// leaves a state whose records are all in the history (records past it are dropped on resume).
#pragma once

#include <cstddef>
#include <exception>
#include <filesystem>
#include <string>
#include <thread>

#include "nashgrid/experiment/training.h"

namespace nashgrid {

class CheckpointFiles {
 public:
  explicit CheckpointFiles(std::filesystem::path dir);
  ~CheckpointFiles();  // waits for a save under way (its error, if any, is lost: call wait())
  CheckpointFiles(const CheckpointFiles&) = delete;
  CheckpointFiles& operator=(const CheckpointFiles&) = delete;
  const std::filesystem::path& state_path() const { return state_; }
  bool exists() const;
  // Saves the run (see above) and returns once both files are on disk. The first save of a
  // fresh run starts a new history.
  void save(const TrainingRun& run);
  // The same, but the writing and flushing (the two fsyncs, most of a save's time) happen on
  // a thread of their own while the run goes on; the bytes are taken from the run before it
  // returns. A kill meanwhile leaves the previous checkpoint, whole. The next call of any
  // member waits for it first.
  void save_in_background(const TrainingRun& run);
  // Waits for a save under way; throws its IoError, if it failed.
  void wait();
  // Restores the run from the two files (InputError naming the file if absent or damaged),
  // then rewrites the history with exactly the restored records.
  void restore(TrainingRun& run);
  // Removes both files (the run is complete).
  void remove();

 private:
  // What a save writes: the history chunk (appended, or the whole history when `fresh`) and
  // the state, in that order.
  void write(const std::string& history, bool fresh, const std::string& state);
  std::filesystem::path state_, history_;
  bool started_ = false;
  std::size_t episodes_saved_ = 0, records_saved_ = 0;
  std::thread writer_;
  std::exception_ptr error_;
};

}  // namespace nashgrid
