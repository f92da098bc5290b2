// One Nash equilibrium of an n-player normal-form game, by a method that always ends:
//  1. the pure equilibria, exactly (nplayer_pure.h), linear in the number of profiles;
//  2. if there is none (or a mixed one is asked for), and if asked for (small_supports), the
//     supports on which every player plays one or two actions, solved in closed form
//     (nplayer_small_support.h): random games almost always have such an equilibrium (if not
//     asked for, they are tried once when a simplicial run of step 3 spends its budget);
//  3. else simplicial subdivision with restarts
//     (nplayer_simpdiv.h) from the centroid, the mesh halved at each restart; a run that spends
//     its pivot budget starts a new sequence from another (seeded) interior point;
//  4. after each restart, Newton's method on the support the approximate fixed point points
//     to (nplayer_newton.h), which turns an approximation into an equilibrium accurate to the
//     last digits when the guessed support is right;
//  5. verification by regret of every profile returned: a profile is returned only if each
//     player's regret is within the tolerance.
// certify() then states what is exact: a rational profile of zero regret (when the support
// system has a rational solution near the one found), or else an exact rational upper bound
// on every player's regret of a stated rational profile (an epsilon-equilibrium certificate).
#pragma once

#include <chrono>
#include <string>
#include <vector>

#include "nashgrid/core/rational.h"
#include "nashgrid/equilibrium/normal_form.h"
#include "nashgrid/equilibrium/nplayer_pure.h"
#include "nashgrid/equilibrium/nplayer_simpdiv.h"
#include "nashgrid/equilibrium/nplayer_small_support.h"

namespace nashgrid {

struct NplayerOptions {
  bool mixed_only = false;          // skip the pure pass (ask for a mixed, possibly pure, profile)
  bool small_supports = false;      // step 2 first (fast; not StageSolver's: see stage_solver.cc)
  double tolerance = 1e-9;          // regret tolerance, relative to the game's payoff range
  int max_restarts = 400;           // over all sequences (the mesh halved at each restart of one)
  long max_pivots = 20000;          // per restart of the first sequence (x4 per sequence)
  long max_total_pivots = 2000000;  // over all restarts: then found = false
  // A steady-clock time after which no pivot is made (checked every 256 pivots and at each
  // restart; then found = false and out_of_time); the epoch (the default): none.
  std::chrono::steady_clock::time_point deadline{};
  double initial_mesh = 0.5;
  double step = 4;  // the projection map's step, in units of 1 / payoff range
};

struct NplayerResult {
  bool found = false;
  bool pure = false;           // from the pure pass
  bool small_support = false;  // from the small-support pass (step 2)
  std::vector<std::vector<double>> strategies;
  std::vector<double> payoffs;
  double max_regret = 0;     // in payoff units, computed in doubles
  int restarts = 0;          // simplicial runs
  long pivots = 0;           // over all runs
  bool newton = false;       // polished by Newton on a support
  bool out_of_time = false;  // stopped by NplayerOptions::deadline before a profile verified
};

class NplayerSolver {
 public:
  // One equilibrium (see above); found = false only if every restart failed to verify, which
  // the tests have not seen; callers turn that into an error.
  NplayerResult solve(const NormalFormGame<double>& game, const NplayerOptions& options = {});

  // The pure equilibria as profile indices (the pass of step 1), for selection rules.
  std::span<const std::size_t> pure_profiles(const NormalFormGame<double>& game) { return pure_.find(game); }

 private:
  PureEquilibriumMarks pure_;
  nplayer::SimplicialSubdivision simpdiv_;
  nplayer::SmallSupportSearch small_;
};

// What is exactly true of a profile found in doubles, for the exact game.
struct NplayerCertificate {
  bool exact = false;                          // `profile` is an exact equilibrium
  std::vector<std::vector<Rational>> profile;  // rational, each player's probabilities sum to 1
  std::vector<Rational> regret_bound;          // exact regret of `profile` per player (0 if exact)
  Rational max_regret_bound;
};
NplayerCertificate certify(const NormalFormGame<Rational>& game,
                           const std::vector<std::vector<double>>& strategies);

}  // namespace nashgrid
