// What a researcher reads at one state of a solved game: the Nash Q table (the paper's
// Tables 1-4), every stage equilibrium of it (exact vertex enumeration of the two
// best-response polytopes, von Stengel 2007), which of them the stationary profile plays,
// the equilibrium path from the state, and the stage equilibria that are self-consistent
// when the state repeats (the paper's Sec. IV-B "perfect information" lower floor).
#pragma once

#include <string>
#include <vector>

#include "nashgrid/analysis/certificate.h"
#include "nashgrid/core/rational.h"
#include "nashgrid/equilibrium/normal_form.h"
#include "nashgrid/game/stochastic_game.h"

namespace nashgrid {

struct StageTable {
  StateId state = -1;
  std::vector<std::vector<std::string>> action_names;  // per player, its legal actions
  std::vector<Rational> q;                             // [joint * n + p], exact
  // Every extreme stage equilibrium of q (two players; for more, every pure one), and the
  // profile's own if it is none of them.
  std::vector<Equilibrium<Rational>> equilibria;
  int chosen = -1;               // index in `equilibria` of the profile's strategies at the state
  std::vector<Rational> values;  // the profile's values at the state
  bool certified = false;        // no one-shot deviation gains at this state
};

// The Q table at s, computed exactly from the certificate's exact values. If the profile's
// own strategies at s are not an extreme equilibrium (e.g. a convex combination), they are
// appended to `equilibria` and marked chosen.
StageTable stage_table(const StochasticGame& game, const Certificate& certificate, StateId s);

// One step of the equilibrium path: the state, every player's strategy there, and the
// next state along the most probable joint action and outcome.
struct PathStep {
  StateId state = -1;
  std::vector<std::vector<Rational>> strategies;  // per player over legal actions
  int joint = -1;                                 // most probable joint action (-1 at the end)
  Rational probability;                           // of that joint action and outcome
};
// Follows the profile from s until a terminal state, a repeated state or `max_steps` steps.
std::vector<PathStep> equilibrium_path(const StochasticGame& game, const ExactPolicy& policy, StateId s,
                                       int max_steps = 64);

// Stage equilibria of s that are consistent with s's own continuation: for each extreme
// equilibrium support of the table at s, the fixed point v(s) = value of the stage game
// Q(s; v(s)) with that support (other states' values held at the certificate's), then the
// whole profile (the certificate's elsewhere) certified again. Two players only.
struct LocalEquilibrium {
  std::vector<std::vector<Rational>> strategies;  // at s
  std::vector<Rational> values;                   // at s, exact (or rational approximation)
  Certificate certificate;                        // of the whole profile with s replaced
};
std::vector<LocalEquilibrium> self_consistent_stage_equilibria(const StochasticGame& game,
                                                               const Certificate& base, StateId s);

// "(Down, Down)" for pure strategies; "(Left 1/2 + Back 1/2, Right)" for mixed ones.
std::string describe_strategies(const StochasticGame& game, StateId s,
                                const std::vector<std::vector<Rational>>& strategies);
// The support pattern only ("(Left+Back, Right)"), for detecting a change of equilibrium.
std::string describe_support(const StochasticGame& game, StateId s,
                             const std::vector<std::vector<double>>& strategies, double tolerance = 1e-9);

}  // namespace nashgrid
