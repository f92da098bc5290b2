// Simplicial subdivision with restarts for n-player games (a fixed-point method that always
// ends): Merrill's restart algorithm (O. H. Merrill 1972, "Applications and extensions of an
// algorithm that computes fixed points of certain upper semi-continuous point to set
// mappings"; see Allgower & Georg, "Numerical Continuation Methods", ch. 12-13), a
// piecewise-linear homotopy path followed through Freudenthal's triangulation of
// R^D x [0, 1] with vector labels, the same family as van der Laan & Talman's product-space
// algorithm that Gambit's simpdiv implements. D = sum_p (m_p - 1): a profile is written by
// each player's first m_p - 1 probabilities.
//
// The map whose fixed points are the Nash equilibria is the projection map
// F(s)_p = proj_simplex(s_p + step * u_p(., s_-p) / range) (Gul, Pearce & Stacchetti 1993), extended
// to all of R^D through the Euclidean retraction onto the product of simplices. At level t = 0
// the labels are x - v, whose only zero is the start v; at t = 1 they are x - F(x). The path
// leaves the start facet, never returns to level 0, stays bounded (every zero of the homotopy
// lies in the product of simplices), so it ends, in finitely many pivots, on a facet at level
// 1: a point where the piecewise-linear interpolation of x - F(x) vanishes, an approximate
// fixed point whose error shrinks with the mesh. Restarting from it on a finer mesh repeats
// the search close to where it ended. Degenerate pivots are resolved by the lexicographic rule.
#pragma once

#include <chrono>
#include <vector>

#include "nashgrid/equilibrium/normal_form.h"

namespace nashgrid::nplayer {

struct SimplicialPath {
  bool ended = false;        // reached level 1 (false: pivot budget spent or numerical breakdown)
  bool out_of_time = false;  // stopped at the deadline (then ended = false)
  long pivots = 0;           // pivots of this run
  std::vector<double> s;     // the approximate fixed point as a flat mixed profile
};

class SimplicialSubdivision {
 public:
  // One run of the homotopy from the flat profile `start` with mesh `delta` (in probability
  // units), the projection map's step `step` / payoff range, at most `max_pivots` pivots,
  // and not past the steady-clock `deadline` (checked every 256 pivots; the epoch: none).
  SimplicialPath run(const NormalFormGame<double>& game, const std::vector<double>& start, double delta,
                     double step, long max_pivots, std::chrono::steady_clock::time_point deadline = {});

 private:
  void label(const std::vector<int>& vertex, double* out);
  void reduce_and_retract(const double* x, std::vector<double>& s);
  bool refactor();

  const NormalFormGame<double>* game_ = nullptr;
  std::vector<int> off_;
  int n_ = 0, d_ = 0;
  double delta_ = 0, alpha_ = 0;
  std::vector<double> origin_, v_;             // grid origin and start, reduced coordinates
  std::vector<int> y0_, perm_, slot_of_pos_;   // Freudenthal simplex: base vertex, order
  std::vector<std::vector<int>> slot_vertex_;  // basic vertices by basis slot
  std::vector<double> b_, binv_;               // basis columns (1, label) by slot, inverse
  std::vector<double> x_, s_, fs_, u_, scratch_, col_, dir_;
};

}  // namespace nashgrid::nplayer
