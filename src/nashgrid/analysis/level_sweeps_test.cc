// The level-ordered sweeps of Nash value iteration (outwards from the terminal states, Jacobi
// within a level, threads sharing a level) against the original Gauss-Seidel sweep in state
// order: far fewer sweeps, the same bits for every number of threads, and mostly the same
// fixed point. Not always: where several stationary points are self-consistent (symmetric
// equilibria tied off the path of play: hu-wellman-gg1's state 6,8 under own:0), the two
// orders can stop at different ones; both are then exact equilibria, checked here.
#include <gtest/gtest.h>

#include <cstdio>
#include <string>

#include "nashgrid/analysis/certificate.h"
#include "nashgrid/analysis/equilibrium_search.h"
#include "nashgrid/analysis/nash_value_iteration.h"
#include "nashgrid/analysis/test_games.h"
#include "nashgrid/core/random.h"
#include "nashgrid/game/compile.h"
#include "nashgrid/scenario/loader.h"

namespace nashgrid {
namespace {

using Order = NashValueIterationOptions::Order;

StochasticGame room(int size) {
  return compile(load_scenario(std::string(NASHGRID_SOURCE_DIR) + "/tests/data/scenarios/room-" +
                               std::to_string(size) + "x" + std::to_string(size) + ".yaml"));
}

struct Compared {
  int both = 0, same = 0;
};

// Runs every default rule both ways; where both converge to exactly certified profiles,
// counts whether the exact values agree everywhere.
Compared compare_orders(const StochasticGame& g, int* sweeps_states = nullptr, int* sweeps_levels = nullptr) {
  Compared c;
  for (const auto& rule : default_selection_rules(g)) {
    NashValueIterationOptions a, b;
    a.selection = b.selection = rule;
    a.order = Order::kStates;
    b.order = Order::kLevels;
    auto ra = nash_value_iteration(g, a), rb = nash_value_iteration(g, b);
    if (!ra.converged || !rb.converged) continue;
    if (sweeps_states) *sweeps_states += ra.iterations;
    if (sweeps_levels) *sweeps_levels += rb.iterations;
    auto ca = certify(g, ra.policy), cb = certify(g, rb.policy);
    EXPECT_TRUE(ca.certified()) << rule.name() << ": " << ca.summary(g);
    EXPECT_TRUE(cb.certified()) << rule.name() << ": " << cb.summary(g);
    if (ca.status != Certificate::Status::kExact || cb.status != Certificate::Status::kExact) continue;
    ++c.both;
    if (ca.values == cb.values) ++c.same;
  }
  return c;
}

TEST(LevelSweeps, PlanPutsEveryStateAfterTheLevelsItCanReachInOneStep) {
  auto g = room(4);
  SweepPlan plan = plan_sweeps(g);
  std::vector<int> level(g.num_states(), 0);
  std::size_t count = 0;
  for (std::size_t l = 0; l + 1 < plan.level_first.size(); ++l)
    for (std::size_t k = plan.level_first[l]; k < plan.level_first[l + 1]; ++k)
      level[plan.order[k]] = static_cast<int>(l) + 1, ++count;
  EXPECT_EQ(count, static_cast<std::size_t>(g.num_states() - g.num_terminal_states()));
  EXPECT_EQ(plan.unreachable, 0u);
  // Level l + 1 holds exactly the states with a successor in level l (terminal: level 0) and
  // none lower.
  for (StateId s = 0; s < g.num_states(); ++s) {
    if (g.is_terminal(s)) continue;
    int lowest = 1 << 30;
    for (int j = 0; j < g.num_joint_actions(s); ++j)
      for (const Transition& t : g.transitions(s, j))
        lowest = std::min(lowest, g.is_terminal(t.next) ? 0 : level[t.next]);
    EXPECT_EQ(level[s], lowest + 1) << g.state_label(s);
  }
}

TEST(LevelSweeps, MostlyTheSameFixedPointAsStateOrderOnBuiltInsAndRooms) {
  int before = 0, after = 0, both = 0, same = 0;
  for (const char* name : {"paper-1", "paper-2", "hu-wellman-gg1", "hu-wellman-gg2"}) {
    auto g = compile(load_scenario(name));
    Compared c = compare_orders(g, &before, &after);
    EXPECT_GT(c.both, 0) << name;
    if (std::string(name).rfind("paper", 0) == 0) {
      EXPECT_EQ(c.same, c.both) << name;
    }
    both += c.both;
    same += c.same;
  }
  int room_before = 0, room_after = 0;
  for (int n : {4}) {
    auto g = room(n);
    Compared c = compare_orders(g, &room_before, &room_after);
    EXPECT_GT(c.both, 0) << n;
    both += c.both;
    same += c.same;
  }
  std::printf("same exact values on %d of %d rule runs; sweeps %d -> %d (rooms %d -> %d)\n", same, both,
              before + room_before, after + room_after, room_before, room_after);
  EXPECT_GE(same * 10, both * 8);
  EXPECT_LT(room_after * 10, room_before)
      << "sweeps in state order " << room_before << ", by levels " << room_after;
}

TEST(LevelSweeps, MostlyTheSameFixedPointAsStateOrderOnRandomGames) {
  Rng rng(20261221);
  int both = 0, same = 0;
  for (int i = 0; i < 40; ++i) {
    auto g = test_games::random_game(rng);
    Compared c = compare_orders(g);
    both += c.both;
    same += c.same;
  }
  std::printf("random games: same exact values on %d of %d rule runs\n", same, both);
  EXPECT_GT(both, 40);
  EXPECT_GE(same * 10, both * 9);
}

TEST(LevelSweeps, SameBitsForEveryThreadCount) {
  auto g = room(12);  // 20,594 states: several chunks per level
  NashValueIterationOptions o;
  o.selection = SelectionRule::parse("first:1");
  o.order = Order::kLevels;
  o.keep_q = false;
  o.threads = 1;
  auto one = nash_value_iteration(g, o);
  ASSERT_TRUE(one.converged) << one.describe(g);
  for (int threads : {2, 3, 5}) {
    o.threads = threads;
    auto r = nash_value_iteration(g, o);
    EXPECT_EQ(r.iterations, one.iterations) << threads;
    EXPECT_EQ(r.residual, one.residual) << threads;
    EXPECT_TRUE(r.values == one.values) << threads;  // bit for bit
    bool same_policy = true;
    for (StateId s = 0; s < g.num_states() && same_policy; ++s) {
      auto x = r.policy.state_strategies(s), y = one.policy.state_strategies(s);
      same_policy = std::equal(x.begin(), x.end(), y.begin(), y.end());
    }
    EXPECT_TRUE(same_policy) << threads;
  }
}

}  // namespace
}  // namespace nashgrid

namespace nashgrid {
namespace {

TEST(Certificate, ThreadedExactCheckAgreesWithDeviationGainsStateByState) {
  // certify_exact's shared-out check against deviation_gains on every state, and against
  // itself on 1 and 3 threads (20,594 states: several chunks).
  auto g = room(12);
  NashValueIterationOptions o;
  o.selection = SelectionRule::parse("welfare");
  o.order = Order::kLevels;
  auto r = nash_value_iteration(g, o);
  ASSERT_TRUE(r.converged);
  ExactPolicy pi = rationalize(g, r.policy);
  // A deliberately wrong profile somewhere, so that some gains are positive.
  for (StateId s = 0; s < g.num_states(); s += 97) {
    if (g.is_terminal(s)) continue;
    auto st = pi.strategy(s, 0);
    for (auto x : st) x = Rational(1, static_cast<long>(st.size()));
  }
  Certificate one = certify_exact(g, pi, 1), three = certify_exact(g, pi, 3);
  EXPECT_EQ(one.max_gain, three.max_gain);
  EXPECT_EQ(one.worst_state, three.worst_state);
  EXPECT_EQ(one.worst_player, three.worst_player);
  EXPECT_EQ(one.worst_action, three.worst_action);
  EXPECT_EQ(one.state_ok, three.state_ok);
  EXPECT_EQ(one.status, Certificate::Status::kViolated);
  Rational best;
  bool first = true;
  StateId where = -1;
  for (StateId s = 0; s < g.num_states(); ++s) {
    if (g.is_terminal(s)) continue;
    bool ok = true;
    for (int p = 0; p < 2; ++p)
      for (const auto& x : deviation_gains(g, pi, one.values, s, p)) {
        if (sgn(x) > 0) ok = false;
        if (first || x > best) first = false, best = x, where = s;
      }
    EXPECT_EQ(one.state_ok[s] != 0, ok) << g.state_label(s);
  }
  EXPECT_EQ(best, one.max_gain);
  EXPECT_EQ(where, one.worst_state);
}

}  // namespace
}  // namespace nashgrid
