// Values of a stationary profile in a discounted stochastic game: the unique solution of
// v = r_pi + beta P_pi v (Shapley 1953; Filar & Vrieze, "Competitive Markov Decision
// Processes", 1997, ch. 2-3). In doubles by Gauss-Seidel sweeps, and exactly in rationals by
// Gaussian elimination on each strongly connected block of P_pi, blocks taken in reverse
// topological order, so a shortest-path profile costs one tiny block per state.
#pragma once

#include <cstdint>
#include <unordered_map>
#include <vector>

#include "nashgrid/analysis/exact_values.h"
#include "nashgrid/analysis/stationary_policy.h"
#include "nashgrid/core/rational.h"
#include "nashgrid/game/stochastic_game.h"

namespace nashgrid {

// values[s * n + p]: player p's expected discounted payoff from s under the profile (0 at
// terminal states). Iterates until the change is below 1e-14 of the value scale.
std::vector<double> evaluate_policy(const StochasticGame& game, const StationaryPolicy& policy);

// The same, exactly, as indices into a table of the distinct values (exact_values.h). A state
// whose players are pure and whose played joint action has one certain outcome (nearly every
// state of a grid game) costs a lookup of r + beta v(next) in a memo of the distinct
// (outcome kind, player, successor value); states on cycles are solved by exact elimination
// per strongly connected block. Throws ModelError when a block has more than `max_block`
// states (exact elimination would be too slow).
ExactValues evaluate_policy_exact(const StochasticGame& game, const ExactPolicy& policy, int max_block = 600);

// The played joint action of s when every player's strategy there is pure (one entry 1, the
// others 0); -1 otherwise.
int pure_joint_action(const StochasticGame& game, const ExactPolicy& policy, StateId s);

// r_k^p + beta v for an outcome kind k, a player p and a value v (by id), each distinct
// triple computed once and interned into `values`.
class BackupMemo {
 public:
  ExactValues::Id backup(const StochasticGame& game, ExactValues& values, std::uint32_t kind, int player,
                         ExactValues::Id next_value);
  static std::uint64_t key(std::uint32_t kind, int player, ExactValues::Id next_value, int n);

 private:
  std::unordered_map<std::uint64_t, ExactValues::Id> ids_;
  Rational x_;
};

// Nash Q-values from state values: q[(joint_offset(s) + joint) * n + p] = r^p(s, a) +
// beta * sum_s' p(s'|s, a) v^p(s'), for every state (exact and double versions).
std::vector<Rational> q_from_values_exact(const StochasticGame& game, const std::vector<Rational>& values);
std::vector<double> q_from_values(const StochasticGame& game, const std::vector<double>& values);
// The Q table of one state only, laid out [joint * n + p].
std::vector<Rational> state_q_exact(const StochasticGame& game, StateId s,
                                    const std::vector<Rational>& values);
std::vector<Rational> state_q_exact(const StochasticGame& game, StateId s, const ExactValues& values);
std::vector<double> state_q(const StochasticGame& game, StateId s, const std::vector<double>& values);

}  // namespace nashgrid
