// Equilibria of n-player games on small supports, in closed form: the first pass of the
// n-player solver's mixed path (nplayer_solver.h), before simplicial subdivision.
//
// Random games almost always have an equilibrium in which every player plays one or two
// actions (Porter, Nudelman & Shoham 2008, "Simple search methods for finding a Nash
// equilibrium", Games Econ. Behav. 63, found small balanced supports first on most game
// families). On such a support each mixing player has one unknown (its probability of the
// first of its two actions) and one equation (it is indifferent between them), multilinear
// in the other mixers' unknowns. With one mixer the equation is a constant (a tie of the pure
// profile; the mixer's probability is then the middle of the interval its opponents' best
// replies allow); with two mixers each equation is linear in the other's unknown; with three
// it reduces to a quadratic in one unknown. Support profiles are tried by the number of
// mixers, then in profile order; every solution is checked against every action of every
// player (regret within the tolerance, computed in doubles on the support's profiles). The
// search is bounded (at most C(n, c) * prod of the players' choices per number of mixers c)
// and may find nothing: the caller goes on to simplicial subdivision.
#pragma once

#include <cstddef>
#include <vector>

#include "nashgrid/equilibrium/normal_form.h"

namespace nashgrid::nplayer {

class SmallSupportSearch {
 public:
  // Searches supports with 1..max_mixers players playing two actions and the others one.
  // True: `s` (flat, nplayer_newton.h's layout) has every player's regret within `tol`.
  bool find(const NormalFormGame<double>& game, double tol, int max_mixers, std::vector<double>& s);

  long candidates() const { return candidates_; }  // support profiles tried by the last find

 private:
  bool try_candidate(int c);
  bool solve_one(int c);
  bool check_players();
  double diff(int i, unsigned bits) const;

  const NormalFormGame<double>* g_ = nullptr;
  int n_ = 0;
  double tol_ = 0, range_ = 1;
  long candidates_ = 0;
  std::vector<std::size_t> stride_;
  std::vector<int> mixer_;           // the mixing players, in order
  std::vector<int> first_, second_;  // per player: its action (pure) or its two actions (mixer)
  std::vector<double> x_;            // per player: probability of first_
  std::vector<double> value_;        // scratch: one player's deviation values
};

}  // namespace nashgrid::nplayer
