#include "nashgrid/analysis/best_response.h"

#include <algorithm>
#include <cmath>

namespace nashgrid {

BestResponse best_response(const StochasticGame& game, const StationaryPolicy& policy, int player) {
  const StateId S = game.num_states();
  const double beta = game.discount();
  double scale = 1;
  for (std::size_t k = 0; k < game.num_outcome_kinds(); ++k)
    for (double r : game.outcome_kind(static_cast<std::uint32_t>(k)).reward)
      scale = std::max(scale, std::abs(r));
  scale /= (1 - beta);
  BestResponse br{std::vector<double>(S, 0.0), std::vector<int>(S, -1)};
  std::vector<double> by_action;
  std::vector<int> local;
  for (int it = 0; it < 100000; ++it) {
    double change = 0;
    for (StateId s = 0; s < S; ++s) {
      if (game.is_terminal(s)) continue;
      const int mine = game.num_actions(s, player);
      by_action.assign(mine, 0.0);
      const int J = game.num_joint_actions(s);
      for (int j = 0; j < J; ++j) {
        // Probability of the others' part of j; this player's own action is free.
        int own = 0;
        const double w = policy.others_probability(game, s, j, player, own);
        if (w == 0) continue;
        double x = 0;
        for (const Transition& t : game.transitions(s, j)) {
          const OutcomeKind& k = game.outcome_kind(t.kind);
          x += k.prob * (k.reward[player] + beta * br.values[t.next]);
        }
        by_action[own] += w * x;
      }
      auto best = std::max_element(by_action.begin(), by_action.end());
      change = std::max(change, std::abs(*best - br.values[s]));
      br.values[s] = *best;
      br.best_action[s] = static_cast<int>(best - by_action.begin());
    }
    if (change <= 1e-14 * scale) break;
  }
  return br;
}

NashConv nash_conv(const StochasticGame& game, const StationaryPolicy& policy) {
  const int n = game.num_players();
  const StateId s0 = game.start_state();
  auto v = evaluate_policy(game, policy);
  NashConv out;
  for (int p = 0; p < n; ++p) {
    double pv = v[static_cast<std::size_t>(s0) * n + p];
    double bv = best_response(game, policy, p).values[s0];
    out.profile_value.push_back(pv);
    out.best_response_value.push_back(bv);
    // Rounding can leave a best response a hair below the profile's own value.
    out.gain.push_back(std::max(0.0, bv - pv));
    out.total += out.gain.back();
  }
  return out;
}

}  // namespace nashgrid
