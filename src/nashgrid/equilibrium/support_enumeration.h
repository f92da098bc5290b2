// Support enumeration for bimatrix games (Dickhaut & Kaplan 1991; Nisan et al., "Algorithmic
// Game Theory" 2007, sec. 3.3): for every pair of supports of equal size k, solve the
// indifference equations of both players and keep solutions that are probability vectors and
// best responses. In a nondegenerate game every equilibrium has supports of equal size and is
// found this way; in a degenerate game (equilibrium components, unequal supports) only the
// equilibria with equal-size supports and a unique solution are found: use
// extreme_equilibria() (vertex_enumeration.h) for the complete set.
#pragma once

#include <chrono>
#include <vector>

#include "nashgrid/core/rational.h"
#include "nashgrid/equilibrium/bimatrix.h"

namespace nashgrid {

// In order of support size k = 1, 2, ..., then of the row support, then the column support
// (each lexicographic). Exact for Rational; doubles use partial pivoting and a tolerance of
// 1e-9 relative to the payoff range.
template <class T>
std::vector<Equilibrium<T>> support_enumeration(const Bimatrix<T>& game);
// The same, exact, stopped at a steady-clock deadline (checked every 64 pairs of supports; the
// epoch: none) with EnumerationStopped (reverse_search.h, kTimeLimit), which carries the
// equilibria found until then.
std::vector<Equilibrium<Rational>> support_enumeration(const Bimatrix<Rational>& game,
                                                       std::chrono::steady_clock::time_point deadline);

namespace detail {
// All ways of choosing `k` of `n` items (0..n-1), each sorted, in lexicographic order; shared
// with the n-player support search.
void combinations(int n, int k, std::vector<std::vector<int>>& out);
}  // namespace detail

}  // namespace nashgrid
