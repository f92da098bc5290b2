// Lemke-Howson for bimatrix games (Lemke & Howson 1964), in the formulation of von Stengel
// (2007, "Equilibrium computation for two-player games", sec. 3.3): complementary pivoting on
// the two best-response polytopes from the artificial equilibrium, dropping label k. Pivots use
// the lexicographic ratio rule, so the path is unique and ends at an extreme equilibrium on
// every input, degenerate ones included (all-zero games, ties, constant rows, dominated actions).
// Labels 0..m-1 are the row player's actions, m..m+n-1 the column player's.
#pragma once

#include <span>
#include <vector>

#include "nashgrid/core/rational.h"
#include "nashgrid/equilibrium/bimatrix.h"
#include "nashgrid/equilibrium/lex_dictionary.h"
#include "nashgrid/equilibrium/normal_form.h"

namespace nashgrid {

// The equilibrium reached by dropping `label` (0 <= label < rows + cols). For doubles the
// path is followed in floating point and the result checked by regret; if the check fails, the
// game is solved again exactly (each double is a rational) and rounded, so the result is always
// an equilibrium. For Rational the arithmetic is exact integer pivoting.
template <class T>
Equilibrium<T> lemke_howson(const Bimatrix<T>& game, int label);

// The distinct equilibria reached from labels 0, 1, ..., m+n-1, in order of the first label
// reaching each.
template <>
Equilibrium<double> lemke_howson(const Bimatrix<double>& game, int label);
template <>
Equilibrium<Rational> lemke_howson(const Bimatrix<Rational>& game, int label);

template <class T>
std::vector<Equilibrium<T>> lemke_howson_all_labels(const Bimatrix<T>& game);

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

// Exact: the strategies reached from `label` (payoffs not computed).
std::vector<std::vector<Rational>> lemke_howson_exact_strategies(const Bimatrix<Rational>& game, int label);

}  // namespace nashgrid
