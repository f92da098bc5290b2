// Values of a stationary profile in a discounted stochastic game: the unique solution of
// v = r_pi + beta P_pi v (Shapley 1953; Filar & Vrieze, "Competitive Markov Decision
// Processes", 1997, ch. 2-3). In doubles by Gauss-Seidel sweeps, and exactly in rationals by
// Gaussian elimination on each strongly connected block of P_pi, blocks taken in reverse
// topological order, so a shortest-path profile costs one tiny block per state.
#pragma once

#include <vector>

#include "nashgrid/analysis/stationary_policy.h"
#include "nashgrid/core/rational.h"
#include "nashgrid/game/stochastic_game.h"

namespace nashgrid {

// values[s * n + p]: player p's expected discounted payoff from s under the profile (0 at
// terminal states). Iterates until the change is below 1e-14 of the value scale.
std::vector<double> evaluate_policy(const StochasticGame& game, const StationaryPolicy& policy);

// The same, exactly. Throws ModelError when a strongly connected block of P_pi has more
// than `max_block` states (exact elimination would be too slow).
std::vector<Rational> evaluate_policy_exact(const StochasticGame& game, const ExactPolicy& policy,
                                            int max_block = 600);

// Nash Q-values from state values: q[(joint_offset(s) + joint) * n + p] = r^p(s, a) +
// beta * sum_s' p(s'|s, a) v^p(s'), for every state (exact and double versions).
std::vector<Rational> q_from_values_exact(const StochasticGame& game, const std::vector<Rational>& values);
std::vector<double> q_from_values(const StochasticGame& game, const std::vector<double>& values);
// The Q table of one state only, laid out [joint * n + p].
std::vector<Rational> state_q_exact(const StochasticGame& game, StateId s,
                                    const std::vector<Rational>& values);
std::vector<double> state_q(const StochasticGame& game, StateId s, const std::vector<double>& values);

}  // namespace nashgrid
