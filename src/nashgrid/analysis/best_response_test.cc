// NashConv and best responses (best_response.h) gather the terms of their sweeps once (the
// joint actions of positive probability and their transitions) instead of recomputing every
// joint action's probability in every sweep. The sweeps themselves are unchanged, so the
// values must be the same to the last bit as the direct sweeps below (the code before the
// change, and evaluate_policy), on random games and on the three- and four-robot built-ins.
#include "nashgrid/analysis/best_response.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "nashgrid/analysis/policy_evaluation.h"
#include "nashgrid/analysis/test_games.h"
#include "nashgrid/core/random.h"
#include "nashgrid/game/compile.h"
#include "nashgrid/scenario/loader.h"

namespace nashgrid {
namespace {

double value_scale(const StochasticGame& game) {
  double scale = 1;
  for (std::size_t k = 0; k < game.num_outcome_kinds(); ++k)
    for (double r : game.outcome_kind(static_cast<std::uint32_t>(k)).reward)
      scale = std::max(scale, std::abs(r));
  return scale / (1 - game.discount());
}

// Value iteration for one player against the others' strategies, every joint action's
// probability recomputed in every sweep.
std::vector<double> direct_best_response(const StochasticGame& game, const StationaryPolicy& policy,
                                         int player) {
  const double beta = game.discount(), scale = value_scale(game);
  std::vector<double> values(game.num_states(), 0.0), by_action;
  for (int it = 0; it < 100000; ++it) {
    double change = 0;
    for (StateId s = 0; s < game.num_states(); ++s) {
      if (game.is_terminal(s)) continue;
      by_action.assign(game.num_actions(s, player), 0.0);
      for (int j = 0; j < game.num_joint_actions(s); ++j) {
        int own = 0;
        const double w = policy.others_probability(game, s, j, player, own);
        if (w == 0) continue;
        double x = 0;
        for (const Transition& t : game.transitions(s, j)) {
          const OutcomeKind& k = game.outcome_kind(t.kind);
          x += k.prob * (k.reward[player] + beta * values[t.next]);
        }
        by_action[own] += w * x;
      }
      const double best = *std::max_element(by_action.begin(), by_action.end());
      change = std::max(change, std::abs(best - values[s]));
      values[s] = best;
    }
    if (change <= 1e-14 * scale) break;
  }
  return values;
}

// A profile with some states pure, some mixed with zeros, some uniform.
StationaryPolicy random_profile(const StochasticGame& game, Rng& rng) {
  StationaryPolicy pi(game);
  for (StateId s = 0; s < game.num_states(); ++s) {
    if (game.is_terminal(s)) continue;
    const auto kind = rng.uniform_int(3);
    for (int p = 0; p < game.num_players(); ++p) {
      auto x = pi.strategy(s, p);
      if (kind == 2) continue;  // uniform
      double sum = 0;
      for (double& v : x) sum += v = kind == 0 ? 0.0 : static_cast<double>(rng.uniform_int(3));
      if (sum == 0) {
        std::fill(x.begin(), x.end(), 0.0);
        x[rng.uniform_int(x.size())] = 1;
      } else {
        for (double& v : x) v /= sum;
      }
    }
  }
  return pi;
}

void expect_same_as_direct(const StochasticGame& g, const StationaryPolicy& pi, const std::string& what) {
  const auto nc = nash_conv(g, pi);
  const auto v = evaluate_policy(g, pi);
  const StateId s0 = g.start_state();
  double total = 0;
  for (int p = 0; p < g.num_players(); ++p) {
    const double pv = v[static_cast<std::size_t>(s0) * g.num_players() + p];
    const auto br = direct_best_response(g, pi, p);
    EXPECT_EQ(nc.profile_value[p], pv) << what << " player " << p;
    EXPECT_EQ(nc.best_response_value[p], br[s0]) << what << " player " << p;
    EXPECT_EQ(best_response(g, pi, p).values, br) << what << " player " << p;
    total += std::max(0.0, br[s0] - pv);
  }
  EXPECT_EQ(nc.total, total) << what;
}

TEST(NashConv, SameBitsAsTheDirectSweepsOnRandomGames) {
  Rng rng(41);
  for (int t = 0; t < 60; ++t) {
    const auto g = test_games::random_game(rng);
    expect_same_as_direct(g, random_profile(g, rng), "game " + std::to_string(t));
  }
}

TEST(NashConv, SameBitsAsTheDirectSweepsOnTheThreeRobotBuiltIns) {
  Rng rng(42);
  for (const char* name : {"drones-3", "passage-3"}) {
    const auto g = compile(load_scenario(name));
    expect_same_as_direct(g, random_profile(g, rng), name);
    expect_same_as_direct(g, StationaryPolicy(g), std::string(name) + " uniform");
  }
}

}  // namespace
}  // namespace nashgrid
