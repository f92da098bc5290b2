// Parameter sweeps: how the equilibrium of a scenario changes with a transition probability
// or the discount (the paper's Sec. V-B thresholds p > 1/102 and the bounds on q). At each
// point Nash value iteration runs and the equilibrium's support at the listed states is
// recorded; where it changes, bisection (in exact rational midpoints) locates the threshold
// to a tolerance, and the simplest rational in the final bracket is verified exactly: both
// neighbouring equilibria must be exact equilibria there, with a deviation gain of exactly 0.
#pragma once

#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "nashgrid/core/rational.h"
#include "nashgrid/equilibrium/stage_solver.h"
#include "nashgrid/game/stochastic_game.h"

namespace nashgrid {

struct SweepOptions {
  std::string param;                // its name, for the output
  Rational from, to, step;          // the grid: from, from + step, ... up to `to`
  std::vector<std::string> states;  // state labels ("5,6"); empty: the start state
  SelectionRule selection;
  double locate_tolerance = 1e-9;  // width of the final bisection bracket
};

struct SweepPoint {
  Rational value;
  std::vector<double> start_values;
  std::vector<std::string> equilibrium;           // per listed state: describe_strategies of the profile
  std::vector<std::string> support;               // per listed state: the support pattern
  std::vector<std::vector<double>> state_values;  // per listed state, per player
  bool certified = false;
};

struct Threshold {
  std::string param;
  double value = 0;
  std::optional<Rational> exact;  // when the simplest rational in the bracket verifies
  std::string state;              // label
  std::string before, after;      // support patterns below and above
  std::string change;             // a sentence
};

struct SweepResult {
  std::vector<SweepPoint> points;
  std::vector<Threshold> thresholds;
};

// `make_game(value)` builds the game with the parameter set to value (throws InputError for a
// value the scenario rejects, e.g. probabilities leaving [0, 1]).
SweepResult sweep(const std::function<StochasticGame(const Rational&)>& make_game,
                  const SweepOptions& options);

// The grid of a FROM:TO:STEP specification; throws InputError if step <= 0 or the grid would
// exceed 100000 points.
std::vector<Rational> sweep_grid(const Rational& from, const Rational& to, const Rational& step);

// The conditions for a given pure joint action at one state to be played in equilibrium, as
// the paper checks them by hand (Sec. V-B: "B_2 >= 50 iff q >= ..."): with `actions` (action
// names, one per player) forced at `state` and the profile Nash value iteration finds
// elsewhere, each player's best one-shot deviation gain there, evaluated exactly. Returned:
// where a player's gain changes sign over the grid (bisection to the tolerance, exact when the
// simplest rational in the bracket makes the gain exactly 0).
struct ForcedPlayThreshold {
  std::string param;
  int player = 0;
  double value = 0;
  std::optional<Rational> exact;
  std::string change;  // a sentence
};
std::vector<ForcedPlayThreshold> forced_play_thresholds(
    const std::function<StochasticGame(const Rational&)>& make_game, const SweepOptions& options,
    const std::string& state, const std::vector<std::string>& actions);

}  // namespace nashgrid
