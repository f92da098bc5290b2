// A proof, in exact rational arithmetic, that a stationary profile is a Nash equilibrium of
// the discounted stochastic game: evaluate it exactly (v = r_pi + beta P_pi v), then check
// that no player gains by a one-shot deviation in any state. By the one-shot deviation
// principle (Blackwell 1965; Filar & Vrieze 1997, Thm 4.6.5) that is enough; if every one-shot
// gain is at most d, no deviation whatever gains more than d / (1 - beta).
#pragma once

#include <string>
#include <vector>

#include "nashgrid/analysis/exact_values.h"
#include "nashgrid/analysis/stationary_policy.h"
#include "nashgrid/core/rational.h"
#include "nashgrid/game/stochastic_game.h"

namespace nashgrid {

struct Certificate {
  enum class Status {
    kExact,        // an exact equilibrium with rational values: every one-shot gain <= 0
    kApproximate,  // no rational fixed point with these supports was found (the exact values
                   // may be irrational); the rational profile below is an exact
                   // epsilon-equilibrium with the tiny epsilon given
    kViolated,     // some player gains by deviating, by more than the tolerance
    kUnchecked,    // the game is too large for exact evaluation (see evaluate_policy_exact)
  };
  Status status = Status::kViolated;
  ExactPolicy policy;        // the exact profile checked
  ExactValues values;        // its exact values, [s * n + p]
  Rational max_gain;         // largest one-shot gain over states, players, actions
  Rational epsilon;          // max(0, max_gain) / (1 - beta): bound on any deviation's gain
  StateId worst_state = -1;  // where max_gain is attained
  int worst_player = -1;
  int worst_action = -1;       // index into legal_actions(worst_state, worst_player)
  std::vector<char> state_ok;  // per state: no one-shot gain > 0 there
  // For kApproximate: what is known of the exact values (see algebraic_values.h), one
  // sentence per player, and whether they are proven irrational.
  std::vector<std::string> value_forms;
  bool proven_irrational = false;
  std::string unchecked_reason;  // for kUnchecked
  bool certified() const { return status == Status::kExact || status == Status::kApproximate; }
  // "exact", "approximate", "violated" or "unchecked": the word the text, JSON, Python and
  // viewer outputs use.
  static const char* status_name(Status s);
  std::string summary(const StochasticGame& game) const;  // one sentence
  // "robot 1 gains 3.2e-12 by playing Up once in state 3,4" (where max_gain is attained).
  std::string worst_deviation(const StochasticGame& game) const;

  explicit Certificate(const StochasticGame& g) : policy(g) {}
  explicit Certificate(ExactPolicy p) : policy(std::move(p)) {}
};

// The smallest decimal with two significant digits that is >= x, written "3.2e-11" (exact:
// x <= the number written); "0" for x <= 0.
std::string decimal_upper_bound(const Rational& x);

// Bytes certify() needs at most for this game (exact values and profile, the exact
// evaluation's Markov chain), estimated without allocating; calibrated on the open rooms.
std::size_t certificate_memory(const StochasticGame& game);

// Checks an exact profile as it is; the one-shot deviation checks of the states are shared
// by `threads` threads (0: all cores) on big games, with the same result for any number.
Certificate certify_exact(const StochasticGame& game, const ExactPolicy& policy, int threads = 1);
Certificate certify_exact(const StochasticGame& game, ExactPolicy&& policy, int threads = 1);

// Certifies a profile computed in doubles (a fixed point of Nash value iteration), in stages,
// each a function of certificate.cc taking the certificate of the stage before:
//  1-3. the profile rounded to small rationals, its exact values and every one-shot
//       deviation gain (certify_exact); an exact equilibrium ends here;
//  4.   two players: keeping each state's supports, the indifference conditions re-solved
//       exactly against the exact values, a few rounds, each checked exactly again;
//  5.   no exact fixed point: the best rational profile is an epsilon-equilibrium when its
//       epsilon is within `tolerance` times the game's payoff scale (its values then solved in
//       closed form where they can be: see algebraic_values.h), else violated.
Certificate certify(const StochasticGame& game, const StationaryPolicy& policy, double tolerance = 1e-9,
                    int threads = 1);

// Exact one-shot deviation gains of every legal action of `player` in s (index into
// legal_actions(s, player)) against the others' strategies, relative to values[s].
std::vector<Rational> deviation_gains(const StochasticGame& game, const ExactPolicy& policy,
                                      const std::vector<Rational>& values, StateId s, int player);
std::vector<Rational> deviation_gains(const StochasticGame& game, const ExactPolicy& policy,
                                      const ExactValues& values, StateId s, int player);

}  // namespace nashgrid
