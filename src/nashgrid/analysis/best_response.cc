#include "nashgrid/analysis/best_response.h"

#include <algorithm>
#include <cmath>

#include "nashgrid/core/odometer.h"

namespace nashgrid {

namespace {

// The value scale of the stopping rule: the largest reward magnitude (at least 1) over 1 - beta.
double value_scale(const StochasticGame& game) {
  double scale = 1;
  for (std::size_t k = 0; k < game.num_outcome_kinds(); ++k)
    for (double r : game.outcome_kind(static_cast<std::uint32_t>(k)).reward)
      scale = std::max(scale, std::abs(r));
  return scale / (1 - game.discount());
}

// Calls f(joint) for the joint actions of s, in increasing order, in which every player but
// `free_player` (-1: none) plays an action of positive probability; the other joint actions
// have probability 0 and the sweeps skipped them one by one. A state of four robots has up to
// 625 joint actions and a learned profile is nearly pure: a few of them are left.
template <class F>
void each_supported_joint(const StochasticGame& game, const StationaryPolicy& policy, StateId s,
                          int free_player, std::vector<std::vector<int>>& support, std::vector<int>& digit,
                          F&& f) {
  const int n = game.num_players();
  support.resize(n);
  digit.assign(n, 0);
  for (int p = 0; p < n; ++p) {
    support[p].clear();
    const auto x = policy.strategy(s, p);
    for (int a = 0; a < game.num_actions(s, p); ++a)
      if (p == free_player || x[a] != 0) support[p].push_back(a);
    if (support[p].empty()) return;
  }
  do {
    int joint = 0;
    for (int p = 0; p < n; ++p) joint = joint * game.num_actions(s, p) + support[p][digit[p]];
    f(joint);
  } while (next_combination(std::span<int>(digit), [&](int p) { return support[p].size(); }) >= 0);
}

// One term of a sweep: weight * (reward + beta * value(next)).
struct Term {
  double w;
  const double* reward;  // the outcome kind's rewards, one per player
  StateId next;
};

// The profile's values by Gauss-Seidel sweeps in state order until the change is below 1e-14
// of the value scale: the arithmetic of evaluate_policy (policy_evaluation.h), operation for
// operation and in the same order, so the values are the same to the last bit; only the terms
// (the joint actions of positive probability and their transitions) are gathered once instead
// of in every sweep.
std::vector<double> evaluate_policy_by_sweeps(const StochasticGame& game, const StationaryPolicy& policy) {
  const int n = game.num_players();
  const StateId S = game.num_states();
  const double beta = game.discount();
  std::vector<std::size_t> first(static_cast<std::size_t>(S) + 1, 0);
  std::vector<Term> terms;
  std::vector<std::vector<int>> support;
  std::vector<int> digit;
  for (StateId s = 0; s < S; ++s) {
    if (!game.is_terminal(s))
      each_supported_joint(game, policy, s, -1, support, digit, [&](int j) {
        const double pj = policy.joint_probability(game, s, j);
        if (pj == 0) return;
        for (const Transition& t : game.transitions(s, j)) {
          const OutcomeKind& k = game.outcome_kind(t.kind);
          terms.push_back({pj * k.prob, k.reward.data(), t.next});
        }
      });
    first[s + 1] = terms.size();
  }
  std::vector<double> v(static_cast<std::size_t>(S) * n, 0.0), acc(n);
  const double scale = value_scale(game);
  for (int it = 0; it < 100000; ++it) {
    double change = 0;
    for (StateId s = 0; s < S; ++s) {
      if (game.is_terminal(s)) continue;
      std::fill(acc.begin(), acc.end(), 0.0);
      for (std::size_t e = first[s]; e < first[s + 1]; ++e) {
        const Term& t = terms[e];
        for (int p = 0; p < n; ++p)
          acc[p] += t.w * (t.reward[p] + beta * v[static_cast<std::size_t>(t.next) * n + p]);
      }
      for (int p = 0; p < n; ++p) {
        double& cur = v[static_cast<std::size_t>(s) * n + p];
        change = std::max(change, std::abs(acc[p] - cur));
        cur = acc[p];
      }
    }
    if (change <= 1e-14 * scale) break;
  }
  return v;
}

}  // namespace

BestResponse best_response(const StochasticGame& game, const StationaryPolicy& policy, int player) {
  const StateId S = game.num_states();
  const double beta = game.discount();
  const double scale = value_scale(game);
  // Per state, the joint actions the others play with positive probability, each with its
  // weight (the others' probability), this player's own action and its transitions
  // (probability, this player's reward, next state), gathered once for every sweep.
  struct Group {
    int own;
    double w;
    std::size_t end;  // its transitions end here in `steps`
  };
  struct Step {
    double prob, reward;
    StateId next;
  };
  std::vector<std::size_t> first(static_cast<std::size_t>(S) + 1, 0);
  std::vector<Group> groups;
  std::vector<Step> steps;
  std::vector<std::vector<int>> support;
  std::vector<int> digit;
  for (StateId s = 0; s < S; ++s) {
    if (!game.is_terminal(s))
      each_supported_joint(game, policy, s, player, support, digit, [&](int j) {
        int own = 0;
        const double w = policy.others_probability(game, s, j, player, own);
        if (w == 0) return;
        for (const Transition& t : game.transitions(s, j)) {
          const OutcomeKind& k = game.outcome_kind(t.kind);
          steps.push_back({k.prob, k.reward[player], t.next});
        }
        groups.push_back({own, w, steps.size()});
      });
    first[s + 1] = groups.size();
  }
  BestResponse br{std::vector<double>(S, 0.0), std::vector<int>(S, -1)};
  std::vector<double> by_action;
  for (int it = 0; it < 100000; ++it) {
    double change = 0;
    std::size_t step = 0;
    for (StateId s = 0; s < S; ++s) {
      if (game.is_terminal(s)) continue;
      by_action.assign(game.num_actions(s, player), 0.0);
      for (std::size_t g = first[s]; g < first[s + 1]; ++g) {
        double x = 0;
        for (; step < groups[g].end; ++step)
          x += steps[step].prob * (steps[step].reward + beta * br.values[steps[step].next]);
        by_action[groups[g].own] += groups[g].w * x;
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
  auto v = evaluate_policy_by_sweeps(game, policy);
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
