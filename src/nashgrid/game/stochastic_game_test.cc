#include "nashgrid/game/stochastic_game.h"

#include <gtest/gtest.h>

#include "nashgrid/core/error.h"
#include "nashgrid/game/environment.h"

namespace nashgrid {
namespace {

// A two-player, two-state game: in state "a" each player picks 0 or 1; (1,1) moves to the
// terminal state "t" with probability 1/2 (both get 10), else stays with reward -1 each.
StochasticGame coin_game() {
  StochasticGameBuilder b(2, {"L", "R"}, {"a", "t"}, Rational(9, 10));
  int a[2] = {0, 0}, t[2] = {1, 1};
  StateId sa = b.add_state(a, false, {{0, 1}, {0, 1}});
  StateId st = b.add_state(t, true, {});
  b.set_start(sa);
  for (int j = 0; j < 4; ++j) {
    if (j == 3) {
      b.add_outcome(sa, j, st, Rational(1, 2), {10, 10});
      b.add_outcome(sa, j, sa, Rational(1, 4), {-1, -1});
      b.add_outcome(sa, j, sa, Rational(1, 4), {-1, -1});  // merged with the previous one
    } else {
      b.add_outcome(sa, j, sa, 1, {0, 0});
    }
  }
  return b.build();
}

TEST(StochasticGame, IndexesJointActionsRowMajor) {
  auto g = coin_game();
  EXPECT_EQ(g.num_states(), 2);
  EXPECT_EQ(g.num_joint_actions(0), 4);
  EXPECT_EQ(g.num_joint_actions(1), 0);
  int la[2] = {1, 0};
  EXPECT_EQ(g.joint_index(0, la), 2);
  EXPECT_EQ(g.local_actions(0, 3), (std::vector<int>{1, 1}));
  EXPECT_TRUE(g.is_terminal(1));
  EXPECT_EQ(g.state_label(0), "a,a");
  EXPECT_EQ(g.find_state_by_label("t,t"), std::optional<StateId>(1));
  EXPECT_FALSE(g.find_state_by_label("a,t").has_value());
  EXPECT_EQ(g.transitions(0, 3).size(), 2u);  // the two 1/4 outcomes were merged
  EXPECT_EQ(g.outcome_kind(g.transitions(0, 3)[1].kind).prob_exact, Rational(1, 2));
}

TEST(StochasticGame, RefusesProbabilitiesThatDoNotSumToOne) {
  StochasticGameBuilder b(1, {"x"}, {"a"}, Rational(1, 2));
  int a[1] = {0};
  StateId s = b.add_state(a, false, {{0}});
  b.set_start(s);
  b.add_outcome(s, 0, s, Rational(1, 3), {0});
  b.add_outcome(s, 0, s, Rational(1, 3), {1});
  try {
    b.build();
    FAIL() << "expected ModelError";
  } catch (const ModelError& e) {
    EXPECT_NE(std::string(e.what()).find("sum to 2/3"), std::string::npos) << e.what();
  }
}

TEST(StochasticGame, RefusesMissingOutcomes) {
  StochasticGameBuilder b(1, {"x", "y"}, {"a"}, Rational(1, 2));
  int a[1] = {0};
  StateId s = b.add_state(a, false, {{0, 1}});
  b.set_start(s);
  EXPECT_THROW(b.add_outcome(s, 1, s, 1, {0}), ModelError);
}

TEST(Environment, SameSeedSameEpisodeAndFrequenciesMatchTheLaw) {
  auto g = coin_game();
  Environment e1(g), e2(g);
  int ends = 0;
  for (std::uint64_t seed = 0; seed < 2000; ++seed) {
    e1.reset(seed);
    e2.reset(seed);
    auto r1 = e1.step(3);
    auto r2 = e2.step(3);
    ASSERT_EQ(r1.next, r2.next);
    ASSERT_EQ(r1.terminated, r2.terminated);
    if (r1.terminated) {
      ++ends;
      EXPECT_EQ(r1.rewards[0], 10);
    } else {
      EXPECT_EQ(r1.rewards[1], -1);
    }
  }
  EXPECT_NEAR(ends, 1000, 150);  // Binomial(2000, 1/2): sd ~ 22
  e1.reset(1);
  EXPECT_THROW(e1.step(7), ModelError);
}

TEST(Environment, TruncatesAtTheStepLimit) {
  auto g = coin_game();
  Environment env(g, 3);
  env.reset(5);
  StepResult r{};
  for (int i = 0; i < 3; ++i) r = env.step(0);
  EXPECT_TRUE(r.truncated);
  EXPECT_FALSE(r.terminated);
}

}  // namespace
}  // namespace nashgrid
