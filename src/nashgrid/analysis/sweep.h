// Parameter sweeps: how the equilibrium of a scenario changes with a transition probability
// or the discount (the paper's Sec. V-B thresholds p > 1/102 and the bounds on q). At each
// point Nash value iteration runs and the equilibrium's support at the listed states is
// recorded; where it changes, bisection (in exact rational midpoints) locates the threshold
// to a tolerance, and the simplest rational in the final bracket is verified exactly: both
// neighbouring equilibria must be exact equilibria there, with a deviation gain of exactly 0.
// Besides the one selected equilibrium, every point records the whole set of extreme stage
// equilibria of the exact Nash Q table at each listed state (two players), and the sweep
// locates where that set changes (an equilibrium appears or vanishes) in the same way: the
// selected profile can hide an equilibrium that the set shows.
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
  // Per listed state: every extreme stage equilibrium of the exact Nash Q table there (two
  // players; empty for more), described exactly, and its support pattern (same order).
  std::vector<std::vector<std::string>> stage_equilibria;
  std::vector<std::vector<std::string>> stage_supports;
  // Per listed state: the pure joint actions that are stage equilibria there when the state's
  // own value is the one they give (it repeats after a collision or a failed move), the other
  // states' values held at the profile's: "(NE, NW) worth 100, 50"; and their patterns.
  std::vector<std::vector<std::string>> repeated_equilibria;
  std::vector<std::vector<std::string>> repeated_supports;
};

struct Threshold {
  std::string param;
  double value = 0;
  std::optional<Rational> exact;  // when the simplest rational in the bracket verifies
  std::string state;              // label
  std::string before, after;      // support patterns below and above
  std::string change;             // a sentence
};

// Where the set of stage equilibria at a state changes: the support patterns that appear and
// vanish as the parameter rises past `value`.
struct SetThreshold {
  std::string param;
  double value = 0;
  // When the simplest rational in the final bracket is a knife edge: there the set, with each
  // equilibrium's best-response sets, differs from the sets on both sides.
  std::optional<Rational> exact;
  std::string state;
  std::vector<std::string> appeared, vanished;  // support patterns
  std::string change;                           // a sentence
};

struct SweepResult {
  std::vector<SweepPoint> points;
  std::vector<Threshold> thresholds;
  std::vector<SetThreshold> set_thresholds;       // of the table's set, per state in parameter order
  std::vector<SetThreshold> repeated_thresholds;  // of the repeated-state set, likewise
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
// At one parameter value: with `actions` held at `state` (the rest as Nash value iteration
// under `rule` solves it), each player's value there and its best one-shot deviation gain
// (>= 0), exactly.
struct ForcedPlay {
  std::vector<Rational> gains, values;
};
ForcedPlay forced_play(const StochasticGame& game, const SelectionRule& rule, const std::string& state,
                       const std::vector<std::string>& actions);

std::vector<ForcedPlayThreshold> forced_play_thresholds(
    const std::function<StochasticGame(const Rational&)>& make_game, const SweepOptions& options,
    const std::string& state, const std::vector<std::string>& actions);

}  // namespace nashgrid
