// The interned exact store (exact_values.h) and the evaluation and certificate built on it,
// against straightforward rational arithmetic: the whole chain of a profile solved as one
// dense exact system, and the one-shot deviation gains of every state from deviation_gains on
// those values, on seeded random games with certain moves (which take the memoized path),
// cycles, self-loops, lotteries and profiles pure in some states and mixed in others.
#include "nashgrid/analysis/exact_values.h"

#include <gtest/gtest.h>

#include "nashgrid/analysis/certificate.h"
#include "nashgrid/analysis/exact_linear.h"
#include "nashgrid/analysis/nash_value_iteration.h"
#include "nashgrid/analysis/policy_evaluation.h"
#include "nashgrid/core/random.h"

namespace nashgrid {
namespace {

TEST(ExactValues, InternsEqualRationalsOnceAndReadsThemBack) {
  ExactValues v(5);
  EXPECT_EQ(v.num_distinct(), 1u);  // 0
  v.set(0, Rational(1, 3));
  v.set(1, Rational(2, 6) * 1);  // the same value by arithmetic
  v.set(2, Rational(-7));
  v.set(3, Rational(1, 3) + Rational(0));
  EXPECT_EQ(v.num_distinct(), 3u);
  EXPECT_EQ(v.id(0), v.id(1));
  EXPECT_EQ(v.id(0), v.id(3));
  EXPECT_EQ(v[2], -7);
  EXPECT_EQ(v[4], 0);
  const std::vector<Rational> back = v.to_vector();
  ASSERT_EQ(back.size(), 5u);
  EXPECT_EQ(back[1], Rational(1, 3));
  EXPECT_EQ(std::vector<Rational>(v.begin() + 1, v.begin() + 3), (std::vector<Rational>{Rational(1, 3), -7}));
  // From rationals that are not canonical: equal values, one id.
  const ExactValues w(std::vector<Rational>{Rational(2, 4), Rational(1, 2), Rational(3)});
  EXPECT_EQ(w.id(0), w.id(1));
  EXPECT_EQ(w[0], Rational(1, 2));
  EXPECT_TRUE(w == ExactValues(std::vector<Rational>{Rational(1, 2), Rational(1, 2), Rational(3)}));
  EXPECT_FALSE(w == v);
  // Many distinct values (the open-addressing table grows) keep their ids.
  ExactValues many(2000);
  for (int i = 0; i < 2000; ++i) many.set(i, Rational(i % 700, 7));
  EXPECT_EQ(many.num_distinct(), 700u);
  for (int i = 0; i < 2000; ++i) {
    Rational x(i % 700, 7);
    x.canonicalize();
    ASSERT_EQ(many[i], x);
  }
}

// A random game with states 0..k-1 in play and state k terminal; most joint actions have one
// certain outcome (to any state: itself, an earlier one, the terminal one), the rest a lottery
// of two; rewards from a small set, so that distinct values repeat as on a grid.
StochasticGame random_chain_game(Rng& rng) {
  const int k = 3 + static_cast<int>(rng.uniform_int(30));
  std::vector<std::string> labels;
  for (int c = 0; c <= k; ++c) labels.push_back("c" + std::to_string(c));
  StochasticGameBuilder b(2, {"a", "b", "c"}, labels, Rational(rng.uniform_int(2) == 0 ? 99 : 9, 100));
  std::vector<int> na1, na2;
  for (int s = 0; s <= k; ++s) {
    int pos[2] = {s, s};
    const int n1 = 1 + static_cast<int>(rng.uniform_int(3)), n2 = 1 + static_cast<int>(rng.uniform_int(3));
    std::vector<std::uint8_t> a1, a2;
    for (int a = 0; a < n1; ++a) a1.push_back(static_cast<std::uint8_t>(a));
    for (int a = 0; a < n2; ++a) a2.push_back(static_cast<std::uint8_t>(a));
    b.add_state(pos, s == k, {a1, a2});
    na1.push_back(n1);
    na2.push_back(n2);
  }
  b.set_start(0);
  const long rewards[] = {0, 0, 0, -1, 100, 3};
  auto reward = [&] { return Rational(rewards[rng.uniform_int(6)]); };
  auto next = [&](int s) {
    const auto r = rng.uniform_int(8);
    if (r == 0) return static_cast<StateId>(s);                       // self-loop
    if (r <= 3) return static_cast<StateId>(k);                       // the terminal state
    if (r == 4) return static_cast<StateId>(rng.uniform_int(k + 1));  // anywhere: cycles
    return static_cast<StateId>(std::min(k, s + 1 + static_cast<int>(rng.uniform_int(3))));  // onwards
  };
  for (int s = 0; s < k; ++s)
    for (int j = 0; j < na1[s] * na2[s]; ++j) {
      if (rng.uniform_int(5) != 0) {
        b.add_outcome(s, j, next(s), 1, {reward(), reward()});
      } else {
        const Rational p(1 + static_cast<long>(rng.uniform_int(3)), 4);
        b.add_outcome(s, j, next(s), p, {reward(), reward()});
        b.add_outcome(s, j, next(s), 1 - p, {reward(), reward()});
      }
    }
  return b.build();
}

// Pure in most states, mixed (thirds and halves) in the others.
ExactPolicy random_mixed_profile(const StochasticGame& g, Rng& rng) {
  ExactPolicy pi(g);
  for (StateId s = 0; s < g.num_states(); ++s)
    for (int p = 0; p < 2; ++p) {
      auto st = pi.strategy(s, p);
      if (st.empty()) continue;
      if (st.size() > 1 && rng.uniform_int(4) == 0) {
        for (auto x : st) x = 0;
        st[0] = Rational(1, 3);
        st[st.size() - 1] = st.get(st.size() - 1) + Rational(2, 3);
        continue;
      }
      const auto pick = rng.uniform_int(st.size());
      for (std::size_t a = 0; a < st.size(); ++a) st[a] = a == pick ? 1 : 0;
    }
  return pi;
}

// The straightforward evaluation: every state in play at once, (I - beta P_pi) v = r_pi as
// one dense exact system, the profile's weights and rewards formed term by term.
std::vector<Rational> dense_values(const StochasticGame& g, const ExactPolicy& pi) {
  const int n = g.num_players();
  std::vector<int> at(g.num_states(), -1);
  int m = 0;
  for (StateId s = 0; s < g.num_states(); ++s)
    if (!g.is_terminal(s)) at[s] = m++;
  std::vector<Rational> A(static_cast<std::size_t>(m) * m), B(static_cast<std::size_t>(m) * n);
  for (StateId s = 0; s < g.num_states(); ++s) {
    if (at[s] < 0) continue;
    A[static_cast<std::size_t>(at[s]) * m + at[s]] += 1;
    for (int j = 0; j < g.num_joint_actions(s); ++j) {
      const Rational pj = pi.joint_probability(g, s, j);
      for (const Transition& t : g.transitions(s, j)) {
        const OutcomeKind& k = g.outcome_kind(t.kind);
        for (int p = 0; p < n; ++p)
          B[static_cast<std::size_t>(at[s]) * n + p] += pj * k.prob_exact * k.reward_exact[p];
        if (at[t.next] >= 0)
          A[static_cast<std::size_t>(at[s]) * m + at[t.next]] -= g.discount_exact() * pj * k.prob_exact;
      }
    }
  }
  auto x = solve_exact(std::move(A), std::move(B), m, n);
  EXPECT_TRUE(x.has_value());
  std::vector<Rational> v(static_cast<std::size_t>(g.num_states()) * n);
  for (StateId s = 0; s < g.num_states(); ++s)
    if (at[s] >= 0)
      for (int p = 0; p < n; ++p)
        v[static_cast<std::size_t>(s) * n + p] = (*x)[static_cast<std::size_t>(at[s]) * n + p];
  return v;
}

TEST(ExactValues, EvaluationMatchesTheDenseExactSolveOnRandomGames) {
  Rng rng(20261222);
  int shared = 0;
  for (int trial = 0; trial < 150; ++trial) {
    const StochasticGame g = random_chain_game(rng);
    const ExactPolicy pi = random_mixed_profile(g, rng);
    const ExactValues v = evaluate_policy_exact(g, pi);
    const std::vector<Rational> ref = dense_values(g, pi);
    ASSERT_EQ(v.size(), ref.size());
    for (std::size_t i = 0; i < ref.size(); ++i)
      ASSERT_EQ(v[i], ref[i]) << "trial " << trial << " entry " << i;
    shared += v.num_distinct() < v.size() ? 1 : 0;
  }
  EXPECT_GT(shared, 100);  // the store did share values
}

TEST(ExactValues, CertificateMatchesStraightforwardDeviationGainsOnRandomGames) {
  Rng rng(71);
  int violated = 0, exact = 0;
  for (int trial = 0; trial < 150; ++trial) {
    const StochasticGame g = random_chain_game(rng);
    // Every other trial the profile Nash value iteration finds (mostly an equilibrium).
    const ExactPolicy pi =
        trial % 2 == 0 ? random_mixed_profile(g, rng) : rationalize(g, nash_value_iteration(g, {}).policy);
    const std::vector<Rational> ref = dense_values(g, pi);
    // The first (state, player, action) in order attaining the largest gain, and the states
    // without a positive gain, from the dense values.
    bool any = false;
    Rational worst;
    StateId worst_state = -1;
    int worst_player = -1, worst_action = -1;
    std::vector<char> ok(g.num_states(), 1);
    for (StateId s = 0; s < g.num_states(); ++s) {
      if (g.is_terminal(s)) continue;
      for (int p = 0; p < 2; ++p) {
        const auto gains = deviation_gains(g, pi, ref, s, p);
        for (int a = 0; a < static_cast<int>(gains.size()); ++a) {
          if (sgn(gains[a]) > 0) ok[s] = 0;
          if (!any || gains[a] > worst) {
            any = true;
            worst = gains[a];
            worst_state = s, worst_player = p, worst_action = a;
          }
        }
      }
    }
    for (int threads : {1, 2}) {
      const Certificate c = certify_exact(g, pi, threads);
      ASSERT_EQ(c.values.to_vector(), ref) << trial;
      ASSERT_EQ(c.max_gain, worst) << trial;
      ASSERT_EQ(c.worst_state, worst_state) << trial;
      ASSERT_EQ(c.worst_player, worst_player) << trial;
      ASSERT_EQ(c.worst_action, worst_action) << trial;
      ASSERT_EQ(c.state_ok, ok) << trial;
      ASSERT_EQ(c.status == Certificate::Status::kExact, sgn(worst) <= 0) << trial;
    }
    (sgn(worst) > 0 ? violated : exact) += 1;
  }
  EXPECT_GT(violated, 20);
  EXPECT_GT(exact, 20);
}

}  // namespace
}  // namespace nashgrid
