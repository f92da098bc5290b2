// Internal (not installed): the reusable floating-point Lemke-Howson path that StageSolver and
// the benchmarks keep between calls. Public callers use lemke_howson.h.
#pragma once

#include <span>
#include <vector>

#include "nashgrid/equilibrium/lemke_howson.h"
#include "nashgrid/equilibrium/lex_dictionary.h"

namespace nashgrid {

// The floating-point path with reusable storage: no allocation once it has seen the largest
// game size. Writes the normalized strategies into x (rows) and y (cols). Returns false when
// the path does not end at an equilibrium: a repeated basis pair (cycle detection), the pivot
// limit (50 (m+n)^2, at least 1000), or an unbounded ray, all three impossible in exact
// arithmetic and possible when the tie tolerance of doubles misjudges a near-degenerate game;
// the caller verifies the result (see StageSolver) and falls back to the exact method, whose
// lexicographic path provably ends. So every call returns after a bounded number of pivots.
class LemkeHowsonWorkspace {
 public:
  enum class Status { kDone, kCycle, kLimit, kUnbounded };
  static const char* status_name(Status s);

  bool solve(std::span<const double> a, std::span<const double> b, int rows, int cols, int label,
             std::span<double> x, std::span<double> y);

  // How the last solve's path ended and how many pivots it made.
  Status last_status() const { return status_; }
  long last_pivots() const { return pivots_; }

 private:
  std::vector<double> sa_, sb_;
  detail::LexDictionary<double> p_, q_;
  Status status_ = Status::kDone;
  long pivots_ = 0;
};

}  // namespace nashgrid
