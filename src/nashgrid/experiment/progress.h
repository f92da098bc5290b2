// A progress bar for long runs, drawn on stderr only when stderr is a terminal (so logs and
// pipes stay clean) and never when quiet: done / total, rate and time left. Thread-safe:
// workers add their steps; one of them redraws at most five times a second.
#pragma once

#include <atomic>
#include <chrono>
#include <cstdint>
#include <mutex>
#include <string>

namespace nashgrid {

class ProgressBar {
 public:
  // enabled = false draws nothing; use stderr_is_terminal() && !quiet.
  ProgressBar(std::string label, std::int64_t total, bool enabled);
  ~ProgressBar();
  void add(std::int64_t done);
  void finish();
  static bool stderr_is_terminal();

 private:
  void draw(bool final);
  std::string label_;
  std::int64_t total_;
  bool enabled_;
  std::atomic<std::int64_t> done_{0};
  std::mutex mutex_;
  std::chrono::steady_clock::time_point start_, last_draw_;
  bool finished_ = false;
};

}  // namespace nashgrid
