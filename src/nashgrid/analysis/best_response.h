// Best responses and NashConv for stationary profiles: with the other players' strategies
// fixed, a player faces a Markov decision process, solved by value iteration (Bellman 1957);
// NashConv (Lanctot et al. 2017, "A Unified Game-Theoretic Approach to Multiagent RL") sums
// what each player gains by best-responding. Zero exactly at a Nash equilibrium.
#pragma once

#include <vector>

#include "nashgrid/analysis/policy_evaluation.h"
#include "nashgrid/analysis/stationary_policy.h"
#include "nashgrid/game/stochastic_game.h"

namespace nashgrid {

// Player `player`'s optimal value in every state against the others' fixed strategies
// (values[s], 0 at terminal states), and an optimal pure reply (best_action[s] = index into
// legal_actions(s, player), -1 at terminal states).
struct BestResponse {
  std::vector<double> values;
  std::vector<int> best_action;
};
BestResponse best_response(const StochasticGame& game, const StationaryPolicy& policy, int player);

// At the start state: each player's value under the profile, its best-response value, the
// gain (best response minus profile value, never below 0) and the sum of the gains.
struct NashConv {
  std::vector<double> profile_value, best_response_value, gain;
  double total = 0;
};
NashConv nash_conv(const StochasticGame& game, const StationaryPolicy& policy);

}  // namespace nashgrid
