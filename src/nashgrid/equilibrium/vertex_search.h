// Internal (not installed): the breadth-first vertex search over lexicographically feasible
// bases behind extreme_equilibria(), and the reusable floating-point workspace StageSolver
// keeps. Public callers use vertex_enumeration.h.
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include "nashgrid/equilibrium/lex_dictionary.h"
#include "nashgrid/equilibrium/mask_map.h"
#include "nashgrid/equilibrium/vertex_enumeration.h"

namespace nashgrid {
namespace detail {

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
