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
#include "nashgrid/equilibrium/lex_dictionary.h"
#include "nashgrid/equilibrium/mask_map.h"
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
// faster where it fits (docs/performance.md has the measurements behind the threshold).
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

// The nonzero vertices of one polytope: tight-label masks and coordinate numerators (scaled
// by an arbitrary positive factor per vertex; normalize to get a mixed strategy).
template <class Num>
struct PolytopeVertices {
  int dim = 0;
  std::vector<std::uint64_t> masks;
  std::vector<Num> coords;
  std::size_t size() const { return masks.size(); }
};

template <class Num>
class VertexSearch {
 public:
  // Breadth-first search over the lex-feasible bases reachable from `start`; records each
  // vertex once. Coordinates are the variables coord_first .. coord_first + dim - 1.
  void run(const LexDictionary<Num>& start, int coord_first, int dim, PolytopeVertices<Num>& out);

 private:
  std::vector<LexDictionary<Num>> queue_;
  // Per queue entry: the nonbasic variables (bit per variable) whose edge is already known to
  // lead to a recorded basis, so that each edge's ratio test is done from one end only.
  std::vector<std::uint64_t> explored_;
  MaskMap bases_;     // basis -> its queue index
  MaskMap vertices_;  // tight-label mask -> 0
};

}  // namespace detail

// Floating-point enumeration with reusable storage (no allocation once warmed up): used by
// StageSolver for the selection rules over all extreme equilibria.
class ExtremeEquilibriaWorkspace {
 public:
  // Returns the number of extreme equilibria, sorted as for extreme_equilibria().
  int solve(std::span<const double> a, std::span<const double> b, int rows, int cols);
  std::span<const double> row_strategy(int k) const { return {&x_[order_[k] * rows_], std::size_t(rows_)}; }
  std::span<const double> col_strategy(int k) const { return {&y_[order_[k] * cols_], std::size_t(cols_)}; }
  double payoff(int k, int player) const { return u_[2 * order_[k] + player]; }

 private:
  int rows_ = 0, cols_ = 0;
  std::vector<double> sa_, sb_, x_, y_, u_;
  std::vector<int> order_;
  detail::LexDictionary<double> p_, q_;
  detail::VertexSearch<double> search_;
  detail::PolytopeVertices<double> vp_, vq_;
};

}  // namespace nashgrid
