// The seam through which analysis/ and learning/ solve stage games: a named selection rule
// picks one equilibrium among many, deterministically. Two players go through Lemke-Howson
// (lexicographic, degenerate-proof) or full enumeration; n > 2 players through the n-player
// methods of this library. One StageSolver per thread: it owns reusable workspaces.
#pragma once

#include <cstdint>
#include <memory>
#include <span>
#include <string>
#include <vector>

#include "nashgrid/equilibrium/normal_form.h"
#include "nashgrid/equilibrium/selection.h"

namespace nashgrid {

// SelectionRule (selection.h) names how one equilibrium is chosen among several.

class StageSolver {
 public:
  explicit StageSolver(SelectionRule rule = {});
  ~StageSolver();
  StageSolver(StageSolver&&) noexcept;
  StageSolver& operator=(StageSolver&&) noexcept;

  const SelectionRule& rule() const { return rule_; }

  // Two players: first:K runs Lemke-Howson in doubles from label K mod (m + n) (an exact
  // re-solve if the result fails the regret check); the other rules pick among all extreme
  // equilibria (vertex enumeration in doubles, exact fallback), in the order documented in
  // vertex_enumeration.h. The enumeration rules cost grows exponentially with the number of
  // actions (see docs/performance.md): meant for up to about 10 actions per player.
  // n != 2 players: the pure equilibria in profile order (found in one pass, nplayer_pure.h),
  // picked by the rule (first:K takes the first); if there are none, the mixed equilibrium of
  // the n-player solver (nplayer_solver.h: simplicial subdivision with restarts, Newton on the
  // support, regret check), whatever the rule; SolverError if nothing verifies, naming the
  // .nfg file the stage game was written to (in the temporary folder).
  // Solves the game whose payoffs are laid out as in NormalFormGame ([profile * n + player],
  // num_actions[p] actions for player p). Writes the chosen equilibrium's mixed strategies
  // concatenated player after player into `strategies` (size sum(num_actions)) and each
  // player's expected payoff into `values` (size n). Never allocates after warm-up for
  // two players with up to 16 actions each. Two players: always returns a profile in
  // which each player's regret is within 1e-9 of that player's own payoff range (plus a few
  // ulps of its payoffs' magnitude); n players: is_nash at 1e-9 of the overall range.
  // Throws SolverError otherwise (for two players the exact fallback rules that out).
  void solve(std::span<const int> num_actions, std::span<const double> payoffs, std::span<double> strategies,
             std::span<double> values);

 private:
  void solve_nplayer(std::span<const int> num_actions, std::span<const double> payoffs,
                     std::span<double> strategies, std::span<double> values, double tol);

  SelectionRule rule_;
  struct Workspace;
  std::unique_ptr<Workspace> ws_;
};

}  // namespace nashgrid
