// The methods that solve one strategic-form game, as one table, and the one function that runs
// them: what `nashgrid solve` (cli/cmd_solve.cc) and `nashgrid.solve` (python/) offer. Each
// caller parses its own options into SolveOptions and renders the SolveResult its own way
// (report/solve_output.h for the command).
//
// Two-player methods solve exactly (lh, all, support, pure); the LP concepts (minimax, ce, cce)
// and the n-player numerical methods (simpdiv, support for more than two players) compute in
// floating point, simpdiv with an exact certificate of the profile it found.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "nashgrid/core/rational.h"
#include "nashgrid/equilibrium/linear_programs.h"
#include "nashgrid/equilibrium/normal_form.h"
#include "nashgrid/equilibrium/nplayer_solver.h"
#include "nashgrid/equilibrium/reverse_search.h"

namespace nashgrid {

enum class SolveMethod {
  kLemkeHowson,       // "lh": one equilibrium, Lemke-Howson from SolveOptions::label
  kAllExtreme,        // "all": every extreme equilibrium
  kSupport,           // "support": support enumeration (two players), support search (more)
  kPure,              // "pure": every pure equilibrium
  kMinimax,           // "minimax": the zero-sum game of player 1's payoffs
  kCorrelated,        // "ce": a correlated equilibrium maximizing SolveOptions::objective
  kCoarseCorrelated,  // "cce": a coarse correlated equilibrium, likewise
  kSimplicial,        // "simpdiv": one equilibrium by simplicial subdivision, certified
};

struct SolveMethodInfo {
  const char* name;
  SolveMethod method;
  bool two_players_only;  // refused on games of more players
  bool floating_only;     // an LP solver: no exact results
};

// Every method, in the order the command's help lists them.
const std::vector<SolveMethodInfo>& solve_methods();
const SolveMethodInfo& solve_method_info(SolveMethod method);
std::vector<std::string> solve_method_names();
// The method of that name; InputError (field "method") naming the choices otherwise.
SolveMethod solve_method_named(const std::string& name);
// lh for two players, simpdiv for more.
SolveMethod default_solve_method(int num_players);
// "utilitarian", "egalitarian", "republican", "libertarian"; InputError (field "objective").
CeObjective ce_objective_named(const std::string& name);

struct SolveOptions {
  SolveMethod method = SolveMethod::kLemkeHowson;
  bool exact = false;  // exact results asked for: refused by the floating-point-only methods
  int label = 0;       // lh's dropped label
  CeObjective objective = CeObjective::kUtilitarian;  // ce, cce (player 1's for libertarian)
  // all: memory, vertices, deadline, keep_going; support and simpdiv: the deadline.
  EnumerationControl control;
  long max_pivots = 0;  // simpdiv: pivots over all its restarts (0: the solver's own budget)
};

struct SolveResult {
  // Nash equilibria in exact arithmetic: lh, all, support on two players, simpdiv's certified
  // profile (with its exact payoffs). Empty for pure (see pure_profiles).
  std::vector<Equilibrium<Rational>> exact;
  // Nash equilibria in doubles: support on more than two players, simpdiv, minimax.
  std::vector<Equilibrium<double>> floating;
  // pure: the pure equilibria as profile indices, increasing (not formed as dense vectors:
  // on a 100000 x 2 game each would be 100,002 numbers).
  std::vector<std::size_t> pure_profiles;
  // ce, cce: the distribution over profiles (last player's action fastest) and its payoffs.
  std::vector<double> distribution, distribution_payoffs;
  std::optional<double> value;                        // minimax: the game's value
  std::optional<NplayerCertificate> certificate;      // simpdiv: what is exactly true
  int restarts = 0;                                   // simpdiv
  long pivots = 0;                                    // simpdiv
  double smallest_regret = 0;                         // simpdiv stopped by a bound: of its best profile
  bool bounded = false;                               // a bound of `control` applied to the method
  std::optional<EnumerationStopped::Reason> stopped;  // the bound that ended the list early
  // What the method went through when stopped: bases (all), pairs of supports (support, two
  // players), support profiles (support, more players), pivots (simpdiv).
  std::uint64_t steps = 0;
  bool may_be_incomplete = false;  // support search for more than two players
  // support on two players: whether the game is degenerate (reverse_search.h is_degenerate),
  // in which case support enumeration can miss equilibria; unset when not checked (the list was
  // cut short, the check ran out of --time-limit, or the game has more than 64 actions).
  std::optional<bool> degenerate;
};

// Checks the options against the game (InputError with the field "method", "label" or
// "exact" and no file: callers name the option as their users write it) and solves.
// `file` names the game in the error for payoffs beyond the range of doubles. A bound of
// `options.control` that stops an enumeration is not an error: the partial list comes back
// with `stopped` set (also simpdiv, stopped by the deadline or max_pivots before a profile
// verified: no equilibrium then). SolverError when simpdiv finds no profile within its tolerance
// and its own budget.
SolveResult solve_game(const NormalFormGame<Rational>& game, const SolveOptions& options,
                       const std::string& file = "");

}  // namespace nashgrid
