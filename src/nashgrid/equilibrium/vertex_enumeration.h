// Every extreme equilibrium of a bimatrix game by vertex enumeration of the two best-response
// polytopes (von Stengel 2007, sec. 3.5; Avis, Rosenberg, Savani & von Stengel 2010, the method
// of lrsnash and Gambit's enummixed): all vertices of P and of Q are found by a graph search over
// lexicographically feasible bases, and the equilibria are the completely labeled vertex pairs.
// The lexicographic perturbation makes the search finite and complete on degenerate games.
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include "nashgrid/core/rational.h"
#include "nashgrid/equilibrium/bimatrix.h"
#include "nashgrid/equilibrium/normal_form.h"
#include "nashgrid/equilibrium/reverse_search.h"

namespace nashgrid {

// Every extreme equilibrium (each pair of vertices of P x Q that is completely labeled), each
// once, in decreasing lexicographic order of (x_0, ..., x_{m-1}, y_0, ..., y_{n-1}): so pure
// equilibria in order of (row, column) come before mixed ones on the same row. Exact for
// Rational (integer pivoting in int64, GMP on overflow); the double version works in floating
// point with a tie tolerance relative to each player's payoff range. Throws Error when
// rows + cols > 64.
template <class T>
std::vector<Equilibrium<T>> extreme_equilibria(const Bimatrix<T>& game);

template <>
std::vector<Equilibrium<double>> extreme_equilibria(const Bimatrix<double>& game);
template <>
std::vector<Equilibrium<Rational>> extreme_equilibria(const Bimatrix<Rational>& game);

// A maximal Nash subset of a degenerate game (Avis et al. 2010, sec. 4; Gambit's enummixed
// "cliques"): sets X of row vertices and Y of column vertices, every pair of which is an
// extreme equilibrium; the convex hulls' product is a set of equilibria. Indices refer to the
// lists `row_strategies` and `col_strategies`.
// The exact enumeration above with bounds (memory, a stop callback). Games whose smaller side
// has at least kReverseSearchFromActions actions are enumerated by reverse search
// (reverse_search.h: memory bounded by the depth of the search tree, about twice the pivots);
// smaller ones by the breadth-first search of both polytopes, which stores every basis and is
// faster where it fits (docs/performance.md has the measurements behind the threshold), unless
// the control bounds the bases or the time (max_vertices, deadline, keep_going): those are kept
// by the reverse search, which then throws EnumerationStopped with the equilibria found.
inline constexpr int kReverseSearchFromActions = 11;
bool use_reverse_search(int rows, int cols);
std::vector<Equilibrium<Rational>> extreme_equilibria(const Bimatrix<Rational>& game,
                                                      const EnumerationControl& control);
// The breadth-first enumeration whatever the size (a reference for tests and benchmarks).
std::vector<Equilibrium<Rational>> extreme_equilibria_breadth_first(const Bimatrix<Rational>& game);

template <class T>
struct NashComponents {
  std::vector<std::vector<T>> row_strategies, col_strategies;
  std::vector<std::pair<std::vector<int>, std::vector<int>>> subsets;
};
template <class T>
NashComponents<T> maximal_nash_subsets(const Bimatrix<T>& game);

namespace detail {

// Sorts exact equilibria into the order extreme_equilibria() promises.
void sort_extreme_equilibria(std::vector<Equilibrium<Rational>>& eqs);
// A player's payoff x^T A y (row player) or x^T B y, exact: the value of a best response in the
// support, which every equilibrium strategy's support is.
Rational exact_payoff(const Bimatrix<Rational>& game, const std::vector<Rational>& x,
                      const std::vector<Rational>& y, bool row_player);

}  // namespace detail

}  // namespace nashgrid
