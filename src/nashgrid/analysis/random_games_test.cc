// Randomized cross-checks of independent methods on small random stochastic games (seeded
// nashgrid::Rng, so every run sees the same games), and properties of the built-in scenarios.
#include <gtest/gtest.h>

#include <algorithm>
#include <set>

#include "nashgrid/analysis/best_response.h"
#include "nashgrid/analysis/certificate.h"
#include "nashgrid/analysis/equilibrium_search.h"
#include "nashgrid/analysis/nash_value_iteration.h"
#include "nashgrid/analysis/policy_evaluation.h"
#include "nashgrid/analysis/test_games.h"
#include "nashgrid/core/random.h"
#include "nashgrid/game/compile.h"
#include "nashgrid/scenario/loader.h"

namespace nashgrid {
namespace {

ExactPolicy random_profile(const StochasticGame& g, Rng& rng) {
  ExactPolicy pi(g);
  for (StateId s = 0; s < g.num_states(); ++s)
    for (int p = 0; p < 2; ++p) {
      auto st = pi.strategy(s, p);
      if (st.empty()) continue;
      Rational left = 1;
      for (std::size_t a = 0; a + 1 < st.size(); ++a) {
        st[a] = left * Rational(static_cast<long>(rng.uniform_int(5)), 4) / 2;  // in [0, left]
        left -= st.get(a);
      }
      st[st.size() - 1] = left;
    }
  return pi;
}

TEST(RandomGames, ExactAndIterativeEvaluationAgree) {
  Rng rng(20261213);
  for (int trial = 0; trial < 60; ++trial) {
    auto g = test_games::random_game(rng);
    auto pi = random_profile(g, rng);
    auto ve = evaluate_policy_exact(g, pi);
    auto vd = evaluate_policy(g, to_double(g, pi));
    for (std::size_t k = 0; k < ve.size(); ++k) ASSERT_NEAR(ve[k].get_d(), vd[k], 1e-9) << trial;
  }
}

// The exact evaluation takes shortcuts for weights of 1 (pure strategies, certain moves) and
// for states off every cycle: on profiles pure in some states and mixed in others, on games
// with and without cycles, its values satisfy the Bellman equation exactly.
TEST(RandomGames, ExactEvaluationSolvesTheBellmanEquationExactly) {
  Rng rng(20261221);
  for (int trial = 0; trial < 80; ++trial) {
    auto g = test_games::random_game(rng);
    auto pi = random_profile(g, rng);
    for (StateId s = 0; s < g.num_states(); ++s)
      for (int p = 0; p < 2; ++p) {
        auto st = pi.strategy(s, p);
        if (st.empty() || rng.uniform_int(3) == 0) continue;  // a third stays mixed
        const auto pick = rng.uniform_int(st.size());
        for (std::size_t a = 0; a < st.size(); ++a) st[a] = a == pick ? 1 : 0;
      }
    const auto v = evaluate_policy_exact(g, pi);
    for (StateId s = 0; s < g.num_states(); ++s) {
      Rational rhs[2];
      if (!g.is_terminal(s)) {
        const auto q = state_q_exact(g, s, v);
        for (int j = 0; j < g.num_joint_actions(s); ++j)
          for (int p = 0; p < 2; ++p)
            rhs[p] += pi.joint_probability(g, s, j) * q[static_cast<std::size_t>(j) * 2 + p];
      }
      for (int p = 0; p < 2; ++p)
        ASSERT_EQ(v[static_cast<std::size_t>(s) * 2 + p], rhs[p]) << trial << " " << s;
    }
  }
}

TEST(RandomGames, BestResponseBoundsEveryOneShotDeviationAndCertificatesMatchNashConv) {
  Rng rng(7);
  int certified = 0;
  for (int trial = 0; trial < 40; ++trial) {
    auto g = test_games::random_game(rng);
    // A random profile: the best-response value (single-agent value iteration) is at least
    // the value of every one-shot deviation (exact), in every state.
    auto pi = random_profile(g, rng);
    auto c = certify_exact(g, pi);
    auto dpi = to_double(g, pi);
    for (int p = 0; p < 2; ++p) {
      auto br = best_response(g, dpi, p);
      for (StateId s = 0; s < g.num_states(); ++s) {
        if (g.is_terminal(s)) continue;
        auto gains = deviation_gains(g, pi, c.values, s, p);
        Rational best = *std::max_element(gains.begin(), gains.end());
        ASSERT_GE(br.values[s] + 1e-9,
                  Rational(c.values[static_cast<std::size_t>(s) * 2 + p] + best).get_d());
      }
    }
    // Nash value iteration need not converge on a general-sum game (it is no contraction),
    // but a fixed point it reaches is a stationary equilibrium: the certificate must accept
    // it, and NashConv (computed independently, by best responses) must be 0.
    NashValueIterationOptions o;
    o.max_iterations = 3000;
    auto r = nash_value_iteration(g, o);
    if (!r.converged) continue;
    auto cr = certify(g, r.policy);
    EXPECT_TRUE(cr.certified()) << trial << ": " << cr.summary(g);
    auto nc = nash_conv(g, to_double(g, cr.policy));
    EXPECT_NEAR(nc.total, 0, 1e-7) << trial;
    ++certified;
  }
  EXPECT_GT(certified, 10);  // value iteration reaches a fixed point on many of the games
}

TEST(BuiltinScenarios, SymmetricPaperScenariosGiveEqualValuesOrMirroredEquilibria) {
  // paper-1 is symmetric under swapping the robots (and mirroring the map): its equilibria
  // found from all selection rules give both robots the same start value.
  auto g1 = compile(load_scenario("paper-1"));
  for (const auto& f : find_equilibria(g1, default_selection_rules(g1))) {
    ASSERT_TRUE(f.certificate.certified());
    const auto s0 = static_cast<std::size_t>(g1.start_state());
    EXPECT_EQ(f.certificate.values[s0 * 2], f.certificate.values[s0 * 2 + 1]);
  }
  // paper-2 and Hu & Wellman's grid game 2 are symmetric too, but their pure equilibria favour
  // one robot: for each start-value pair (a, b) found, (b, a) is found as well.
  for (const char* name : {"paper-2", "hu-wellman-gg2"}) {
    auto g = compile(load_scenario(name));
    std::set<std::pair<Rational, Rational>> pairs;
    for (const auto& f : find_equilibria(g, default_selection_rules(g))) {
      ASSERT_TRUE(f.certificate.certified()) << name;
      const auto s0 = static_cast<std::size_t>(g.start_state());
      pairs.insert({f.certificate.values[s0 * 2], f.certificate.values[s0 * 2 + 1]});
    }
    for (const auto& [a, b] : pairs) {
      EXPECT_TRUE(pairs.count({b, a})) << name << " " << to_string(a);
    }
    if (std::string(name) == "hu-wellman-gg2") {
      EXPECT_GE(pairs.size(), 3u);  // Hu & Wellman: three
    }
  }
}

}  // namespace
}  // namespace nashgrid
