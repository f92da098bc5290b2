#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "nashgrid/analysis/best_response.h"
#include "nashgrid/analysis/certificate.h"
#include "nashgrid/analysis/equilibrium_search.h"
#include "nashgrid/analysis/nash_value_iteration.h"
#include "nashgrid/analysis/stage_table.h"
#include "nashgrid/analysis/sweep.h"
#include "nashgrid/analysis/test_games.h"

namespace nashgrid {
namespace {

using namespace test_games;

TEST(NashValueIteration, CorridorValuesAreDiscountedShortestPaths) {
  // Both corridors 3 long, beta = 99/100: both arrive on move 3, v = 100 * 0.99^2 = 98.01.
  auto g = corridor_game(3, 3, Rational(99, 100));
  auto r = nash_value_iteration(g, {});
  ASSERT_TRUE(r.converged);
  StateId s0 = g.start_state();
  EXPECT_NEAR(r.values[s0 * 2], 98.01, 1e-11);
  EXPECT_NEAR(r.values[s0 * 2 + 1], 98.01, 1e-11);
  auto c = certify(g, r.policy);
  EXPECT_EQ(c.status, Certificate::Status::kExact) << c.summary(g);
  EXPECT_EQ(c.values[s0 * 2], Rational(9801, 100));
  EXPECT_NEAR(nash_conv(g, r.policy).total, 0, 1e-9);
  // The q table agrees with r + beta v: at the start (Fwd, Fwd) leads to (a1, b1), worth
  // 100 * 0.99 = 99, so Q = 0 + 0.99 * 99 = 98.01.
  EXPECT_NEAR(r.q[(g.joint_offset(s0) + 0) * 2], 98.01, 1e-11);
  auto path = equilibrium_path(g, c.policy, s0);
  ASSERT_EQ(path.size(), 4u);
  EXPECT_EQ(g.state_label(path[1].state), "a1,b1");
  EXPECT_EQ(g.state_label(path[3].state), "a3,b3");
  EXPECT_TRUE(g.is_terminal(path[3].state));
}

TEST(NashValueIteration, EveryRuleGivesACertifiedEquilibrium) {
  // Property over games x rules: whatever the selection, the fixed point is an equilibrium.
  std::vector<StochasticGame> games;
  games.push_back(corridor_game(2, 3, Rational(9, 10)));
  games.push_back(anti_coordination_game(Rational(9, 10), 100, -1));
  games.push_back(contest_game(Rational(1, 3), Rational(99, 100)));
  games.push_back(contest_game(Rational(1, 200), Rational(99, 100)));
  for (const auto& g : games)
    for (const auto& rule : default_selection_rules(g)) {
      NashValueIterationOptions o;
      o.selection = rule;
      auto r = nash_value_iteration(g, o);
      EXPECT_TRUE(r.converged) << rule.name();
      auto c = certify(g, r.policy);
      EXPECT_TRUE(c.certified()) << rule.name() << ": " << c.summary(g);
      for (StateId s = 0; s < g.num_states(); ++s) {
        if (g.is_terminal(s)) continue;
        for (int p = 0; p < 2; ++p) {
          double sum = 0;
          for (double x : r.policy.strategy(s, p)) sum += x;
          EXPECT_NEAR(sum, 1, 1e-12);
        }
      }
    }
}

TEST(NashValueIteration, ContestMatchesTheHandSolution) {
  // p = 1/3, beta = 99/100, (Go, Go): A = 100/3 + 50/3 + 1/3 * 99/100 A  =>  A (1 - 33/100)
  // = 50  =>  A = 5000/67 for both (> 50, so neither prefers to Wait: Wait pays 50).
  auto g = contest_game(Rational(1, 3), Rational(99, 100));
  auto r = nash_value_iteration(g, {});
  auto c = certify(g, r.policy);
  ASSERT_EQ(c.status, Certificate::Status::kExact);
  EXPECT_EQ(c.values[0], Rational(5000, 67));
  EXPECT_EQ(c.values[1], Rational(5000, 67));
  auto t = stage_table(g, c, 0);
  EXPECT_TRUE(t.certified);
  // Q(Go, Go) = A itself; Q(Wait, Wait) = -1 + 99/100 * 5000/67 = 4883/67.
  EXPECT_EQ(t.q[0], Rational(5000, 67));
  EXPECT_EQ(t.q[3 * 2], Rational(4883, 67));
  // Stage equilibria of that table: (Go, Go) is the only one (Go strictly dominates).
  ASSERT_EQ(t.equilibria.size(), 1u);
  EXPECT_EQ(t.chosen, 0);
  EXPECT_EQ(describe_strategies(g, 0, t.equilibria[0].strategies), "(Go, Go)");
}

TEST(EquilibriumSearch, FindsThePureAndMixedEquilibriaOfTheLowerFloor) {
  auto g = anti_coordination_game(Rational(9, 10), 100, -1);
  auto found = find_equilibria(g, default_selection_rules(g));
  ASSERT_FALSE(found.empty());
  for (const auto& f : found) EXPECT_TRUE(f.certificate.certified()) << f.rules[0];
  // Self-consistent stage equilibria at s from the first one: (Left, Right) and (Right,
  // Left) worth 100, and the mixed one worth exactly 90 (see certificate_test).
  auto local = self_consistent_stage_equilibria(g, found[0].certificate, 0);
  ASSERT_EQ(local.size(), 3u);
  int mixed = 0, pure = 0;
  for (const auto& le : local) {
    EXPECT_EQ(le.certificate.status, Certificate::Status::kExact);
    if (le.values[0] == 90) {
      ++mixed;
      EXPECT_EQ(le.strategies[0][0], Rational(1, 2));
    }
    if (le.values[0] == 100) ++pure;
  }
  EXPECT_EQ(mixed, 1);
  EXPECT_EQ(pure, 2);
}

TEST(Sweep, LocatesTheContestThresholdExactly) {
  // (Go, Go) is an equilibrium iff its value R = 150 p / (1 - 99/100 (1 - 2p)) is at least
  // Wait's 50: 150 p >= 50 (1/100 + 198 p / 100) = 1/2 + 99 p  <=>  p >= 1/102. Below it,
  // (Go, Wait) holds: robot 2's Go pays 150 p + (1 - 2p) 99/100 * 50 = 99/2 + 51 p < 50
  // iff p < 1/102. So the support changes exactly at p = 1/102.
  SweepOptions o;
  o.param = "p";
  o.from = Rational(1, 200);
  o.to = Rational(1, 20);
  o.step = Rational(1, 200);
  auto res = sweep([](const Rational& p) { return contest_game(p, Rational(99, 100)); }, o);
  ASSERT_EQ(res.points.size(), 10u);
  ASSERT_EQ(res.thresholds.size(), 1u);
  const auto& t = res.thresholds[0];
  ASSERT_TRUE(t.exact.has_value()) << t.change;
  EXPECT_EQ(*t.exact, Rational(1, 102));
  EXPECT_NEAR(t.value, 1.0 / 102, 1e-9);
  EXPECT_EQ(t.after, "(Go, Go)");
  for (const auto& pt : res.points) EXPECT_TRUE(pt.certified);
}

TEST(Sweep, RepeatedStateSetOfTheContestChangesExactlyAtOneOver102) {
  // With the state's own value the one the joint action gives: (Go, Wait) is worth (100, 50),
  // and robot 2's Go then pays 150 p + (1 - 2p) 99/100 * 50 = 99/2 + 51 p, more than 50 iff
  // p > 1/102 (robot 1's Wait pays -1 + 99 < 100). (Go, Go) is worth R = 150 p / (1 - 99/100
  // (1 - 2p)) to each, at least Wait's 50 iff p >= 1/102. So below 1/102 the set is {(Go,
  // Wait), (Wait, Go)}, above it {(Go, Go)}, and at 1/102 all three hold with a tie.
  SweepOptions o;
  o.param = "p";
  o.from = Rational(1, 200);
  o.to = Rational(1, 20);
  o.step = Rational(1, 200);
  auto res = sweep([](const Rational& p) { return contest_game(p, Rational(99, 100)); }, o);
  ASSERT_EQ(res.points.size(), 10u);
  const std::vector<std::string> low{"(Go, Wait)", "(Wait, Go)"}, high{"(Go, Go)"};
  EXPECT_EQ(res.points.front().repeated_supports[0], low);
  EXPECT_EQ(res.points.back().repeated_supports[0], high);
  ASSERT_EQ(res.repeated_thresholds.size(), 1u);
  const auto& t = res.repeated_thresholds[0];
  ASSERT_TRUE(t.exact.has_value()) << t.change;
  EXPECT_EQ(*t.exact, Rational(1, 102));
  EXPECT_EQ(t.appeared, high);
  EXPECT_EQ(t.vanished, low);
  // The first point's (Go, Wait) is worth exactly (100, 50).
  EXPECT_NE(res.points.front().repeated_equilibria[0][0].find("worth 100, 50"), std::string::npos)
      << res.points.front().repeated_equilibria[0][0];
}

TEST(Sweep, TableSetHoldsTheSelectedEquilibriumAndChangesWhereItDoes) {
  // The set of extreme stage equilibria of the exact table always holds the selected pure
  // profile, so where the selected support changes (at 1/102, see above) the set changes too,
  // and the same knife edge is found exactly.
  SweepOptions o;
  o.param = "p";
  o.from = Rational(1, 200);
  o.to = Rational(1, 20);
  o.step = Rational(1, 200);
  auto res = sweep([](const Rational& p) { return contest_game(p, Rational(99, 100)); }, o);
  for (const auto& pt : res.points) {
    const auto& sup = pt.stage_supports[0];
    EXPECT_NE(std::find(sup.begin(), sup.end(), pt.support[0]), sup.end()) << pt.support[0];
    EXPECT_EQ(pt.stage_equilibria[0].size(), sup.size());
  }
  bool at = false;
  for (const auto& t : res.set_thresholds) at = at || (t.exact && *t.exact == Rational(1, 102));
  EXPECT_TRUE(at) << (res.set_thresholds.empty() ? "no change found" : res.set_thresholds[0].change);
}

TEST(Sweep, DiscountThresholdIsFoundFromAGridThatMissesIt) {
  // In the contest with discount beta, (Go, Go) needs 150 p >= 50 (1 - beta (1 - 2p)). With
  // p = 1/102 fixed and beta swept, the threshold beta* solves 150/102 = 50 (1 - beta*
  // 100/102): beta* = 99/100 exactly -- rational. So sweep the discount near it and expect
  // 99/100 back exactly, located from a grid that does not contain it.
  SweepOptions o;
  o.param = "discount";
  o.from = Rational(97, 100) + Rational(1, 300);
  o.to = Rational(1);
  o.to -= Rational(1, 300);
  o.step = Rational(1, 150);
  auto res = sweep([](const Rational& b) { return contest_game(Rational(1, 102), b); }, o);
  ASSERT_EQ(res.thresholds.size(), 1u);
  ASSERT_TRUE(res.thresholds[0].exact.has_value());
  EXPECT_EQ(*res.thresholds[0].exact, Rational(99, 100));
}

TEST(NashValueIteration, ThreePlayersWithADominantAction) {
  // Three robots each pick Left or Right once; Right pays its chooser 2 and everyone else
  // -1 (whatever the others do), then the game ends. Right is dominant: (R, R, R) pays each
  // 2 - 1 - 1 = 0, and deviating to Left pays -2: an exact equilibrium worth 0 each.
  StochasticGameBuilder b(3, {"Left", "Right"}, {"s", "t"}, Rational(1, 2));
  int s[3] = {0, 0, 0}, t[3] = {1, 1, 1};
  StateId ss = b.add_state(s, false, {{0, 1}, {0, 1}, {0, 1}});
  StateId tt = b.add_state(t, true, {});
  b.set_start(ss);
  for (int j = 0; j < 8; ++j) {
    std::vector<Rational> r(3, 0);
    for (int p = 0; p < 3; ++p)
      if ((j >> (2 - p)) & 1)
        for (int q = 0; q < 3; ++q) r[q] += q == p ? 2 : -1;
    b.add_outcome(ss, j, tt, 1, r);
  }
  auto g = b.build();
  auto res = nash_value_iteration(g, {});
  ASSERT_TRUE(res.converged);
  auto c = certify(g, res.policy);
  ASSERT_EQ(c.status, Certificate::Status::kExact) << c.summary(g);
  for (int p = 0; p < 3; ++p) {
    EXPECT_EQ(c.values[p], 0);
    EXPECT_EQ(c.policy.strategy(0, p)[1], 1);
  }
  auto table = stage_table(g, c, 0);
  ASSERT_EQ(table.equilibria.size(), 1u);  // n > 2: the profile's own equilibrium only
  EXPECT_EQ(table.q.size(), 8u * 3);
  EXPECT_EQ(table.q[7 * 3], 0);  // (R, R, R)
}

TEST(Sweep, ForcedPlayConditionsAreTheHandInequalities) {
  // With (Go, Go) forced, robot 1's best deviation (Wait, paying 50) gains 50 - R(p), R as in
  // LocatesTheContestThresholdExactly: positive iff p < 1/102, for both robots by symmetry.
  SweepOptions o;
  o.param = "p";
  o.from = Rational(1, 200);
  o.to = Rational(1, 20);
  o.step = Rational(1, 200);
  auto th = forced_play_thresholds([](const Rational& p) { return contest_game(p, Rational(99, 100)); }, o,
                                   "s,s", {"Go", "Go"});
  ASSERT_EQ(th.size(), 2u);
  for (const auto& t : th) {
    ASSERT_TRUE(t.exact.has_value()) << t.change;
    EXPECT_EQ(*t.exact, Rational(1, 102));
  }
  EXPECT_NE(th[0].change.find("stops gaining"), std::string::npos) << th[0].change;
}

}  // namespace
}  // namespace nashgrid

namespace nashgrid {
namespace {

TEST(EquilibriumSearch, FallbackRulesAreTheOthersByPayoffFirstThenBounded) {
  auto g = anti_coordination_game(Rational(9, 10), 100, -1);
  const auto all = default_selection_rules(g);
  SelectionRule first0;  // first:0
  auto names = [](const std::vector<SelectionRule>& rules) {
    std::vector<std::string> out;
    for (const auto& r : rules) out.push_back(r.name());
    return out;
  };
  const auto fb = names(fallback_selection_rules(g, first0));
  // Every default rule but the failed one, each once.
  ASSERT_EQ(fb.size() + 1, all.size());
  for (const auto& r : all)
    EXPECT_EQ(std::count(fb.begin(), fb.end(), r.name()), r.name() == "first:0" ? 0 : 1) << r.name();
  // The rules that pick by payoff come before every first:K.
  std::size_t last_payoff = 0, first_label = fb.size();
  for (std::size_t i = 0; i < fb.size(); ++i) {
    if (fb[i].rfind("first:", 0) == 0)
      first_label = std::min(first_label, i);
    else
      last_payoff = i;
  }
  EXPECT_LT(last_payoff, first_label);
  EXPECT_EQ(fb.front(), "welfare");
  const auto two = names(fallback_selection_rules(g, first0, 2));
  EXPECT_EQ(two, std::vector<std::string>(fb.begin(), fb.begin() + 2));
  const auto without_welfare = names(fallback_selection_rules(g, SelectionRule::parse("welfare")));
  EXPECT_EQ(std::count(without_welfare.begin(), without_welfare.end(), "welfare"), 0);
  EXPECT_EQ(std::count(without_welfare.begin(), without_welfare.end(), "first:0"), 1);
}

}  // namespace
}  // namespace nashgrid
