// Nash value iteration ends on every game: at a fixed point, at an oscillation of the selected
// stage equilibria (found on issue 9's open 5x5 room, where Lemke-Howson from label 0 flips
// between two equilibria every sweep), or at its sweep budget.
#include <gtest/gtest.h>

#include <cmath>

#include "nashgrid/analysis/certificate.h"
#include "nashgrid/analysis/equilibrium_search.h"
#include "nashgrid/analysis/nash_value_iteration.h"
#include "nashgrid/analysis/test_games.h"
#include "nashgrid/game/compile.h"
#include "nashgrid/scenario/loader.h"

namespace nashgrid {
namespace {

using Outcome = NashValueIterationResult::Outcome;

StochasticGame room(int size) {
  const std::string path = std::string(NASHGRID_SOURCE_DIR) + "/tests/data/scenarios/room-" +
                           std::to_string(size) + "x" + std::to_string(size) + ".yaml";
  return compile(load_scenario(path));
}

// A rule whose values neither settle nor cycle (soak case: three robots, first:0): the largest
// change per sweep stays put, so the rule is stopped as stalled long before its budget.
TEST(NashValueIteration, AStallWithoutProgressEndsTheRule) {
  auto g = compile(load_scenario(std::string(NASHGRID_SOURCE_DIR) + "/tests/data/scenarios/soak-stall.yaml"));
  NashValueIterationOptions o;
  o.selection = SelectionRule::parse("first:0");
  auto r = nash_value_iteration(g, o);
  ASSERT_EQ(r.outcome, Outcome::kStalled) << r.describe(g);
  EXPECT_FALSE(r.converged);
  EXPECT_EQ(r.period, stall_block(g.discount()));
  EXPECT_EQ(r.iterations % r.period, 0);  // checked at the end of a block
  EXPECT_LT(r.iterations, r.budget / 3);
  const std::string text = r.describe(g);
  EXPECT_NE(text.find("no stationary point after " + std::to_string(r.iterations) + " sweeps"),
            std::string::npos)
      << text;
  EXPECT_NE(text.find("no progress"), std::string::npos) << text;
  // The stall is real: swept on without the detector for another block, the largest change
  // has not halved.
  o.detect_oscillation = false;
  o.max_iterations = r.iterations + stall_block(g.discount());
  auto b = nash_value_iteration(g, o);
  EXPECT_EQ(b.outcome, Outcome::kBudget);
  EXPECT_GE(b.residual, 0.5 * r.residual);
}

TEST(StallBlock, SweepsForAContractionToShrinkAHundredfold) {
  EXPECT_EQ(stall_block(0.5), 100);
  // 0.99^458 > 0.01 >= 0.99^459 (checked here by hand).
  EXPECT_GT(std::pow(0.99, 458), 0.01);
  EXPECT_LE(std::pow(0.99, 459), 0.01);
  EXPECT_EQ(stall_block(0.99), 459);
}

TEST(SweepBudget, TwiceTheContractionSweepsPlusAThousand) {
  // 0.99^k <= 1e-13 first at k = 2979 (checked here by hand), so 2 * 2979 + 1000.
  EXPECT_LT(std::pow(0.99, 2979), 1e-13);
  EXPECT_GT(std::pow(0.99, 2978), 1e-13);
  EXPECT_EQ(sweep_budget(0.99, 1e-13), 6958);
  EXPECT_GT(sweep_budget(0.999, 1e-13), sweep_budget(0.99, 1e-13));
  EXPECT_EQ(sweep_budget(0, 1e-13), 1000);
}

TEST(NashValueIteration, OscillationOfTheSelectionIsDetectedAndReported) {
  auto g = room(5);
  NashValueIterationOptions o;
  o.selection = SelectionRule::parse("first:0");
  o.order = NashValueIterationOptions::Order::kStates;
  auto r = nash_value_iteration(g, o);
  EXPECT_FALSE(r.converged);
  ASSERT_EQ(r.outcome, Outcome::kOscillating) << r.describe(g);
  EXPECT_GE(r.period, 2);
  EXPECT_LT(r.iterations, 1000);  // not the budget
  ASSERT_FALSE(r.oscillating_states.empty());
  for (StateId s : r.oscillating_states) EXPECT_FALSE(g.is_terminal(s));
  const std::string text = r.describe(g);
  EXPECT_NE(text.find("no stationary point after " + std::to_string(r.iterations) + " sweeps"),
            std::string::npos)
      << text;
  EXPECT_NE(text.find(g.state_label(r.oscillating_states[0])), std::string::npos) << text;
  // Without the detector the same run sweeps on to its budget.
  o.detect_oscillation = false;
  o.max_iterations = 300;
  auto b = nash_value_iteration(g, o);
  EXPECT_EQ(b.outcome, Outcome::kBudget);
  EXPECT_EQ(b.iterations, 300);
  EXPECT_GT(b.residual, 1e-3);
}

TEST(NashValueIteration, ConvergingRulesAreNotFlaggedAndBudgetsHold) {
  auto g = room(4);
  for (const auto& rule : default_selection_rules(g)) {
    NashValueIterationOptions o;
    o.selection = rule;
    auto r = nash_value_iteration(g, o);
    EXPECT_EQ(r.outcome, Outcome::kConverged) << rule.name() << ": " << r.describe(g);
    EXPECT_EQ(r.budget, sweep_budget(g.discount(), o.tolerance));
  }
  NashValueIterationOptions o;
  o.order = NashValueIterationOptions::Order::kStates;
  o.max_iterations = 3;
  auto r = nash_value_iteration(g, o);
  EXPECT_EQ(r.outcome, Outcome::kBudget);
  EXPECT_EQ(r.iterations, 3);
  EXPECT_NE(r.describe(g).find("budget of 3 sweeps"), std::string::npos);
  int calls = 0;
  o.max_iterations = 0;
  o.on_sweep = [&](const NashValueIterationProgress& p) {
    EXPECT_EQ(p.sweep, ++calls);
    return p.sweep < 2;
  };
  r = nash_value_iteration(g, o);
  EXPECT_EQ(r.outcome, Outcome::kStopped);
  EXPECT_EQ(r.iterations, 2);
}

TEST(EquilibriumSearch, ARuleThatOscillatesIsReportedAloneAndNotCertified) {
  auto g = room(5);
  auto found = find_equilibria(g, default_selection_rules(g));
  bool saw = false;
  for (const auto& f : found) {
    if (f.converged) {
      EXPECT_TRUE(f.certificate.certified()) << f.rules[0] << ": " << f.certificate.summary(g);
      continue;
    }
    ASSERT_EQ(f.rules.size(), 1u);
    if (f.rules[0] == "first:0") saw = true;
    EXPECT_EQ(f.outcome, Outcome::kOscillating);
    EXPECT_EQ(f.certificate.status, Certificate::Status::kUnchecked);
    EXPECT_NE(f.outcome_text.find("no stationary point"), std::string::npos);
  }
  EXPECT_TRUE(saw);
}

TEST(NashValueIteration, ThreeRobotsEndCertified) {
  // The same mechanism for n players: three robots in a small warehouse.
  auto g = compile(load_scenario(std::string(NASHGRID_SOURCE_DIR) + "/tests/data/scenarios/warehouse.yaml"));
  ASSERT_EQ(g.num_players(), 3);
  NashValueIterationOptions o;
  auto r = nash_value_iteration(g, o);
  EXPECT_EQ(r.outcome, Outcome::kConverged) << r.describe(g);
  auto c = certify(g, r.policy);
  EXPECT_TRUE(c.certified()) << c.summary(g);
}

TEST(Certificate, DecimalUpperBoundIsAnExactUpperBound) {
  EXPECT_EQ(decimal_upper_bound(Rational(0)), "0");
  EXPECT_EQ(decimal_upper_bound(Rational("157/100000000000")), "1.6e-9");
  EXPECT_EQ(decimal_upper_bound(Rational("15/10000000000")), "1.5e-9");  // exact: not rounded up
  EXPECT_EQ(decimal_upper_bound(Rational(999, 1000)), "1.0e0");
  EXPECT_EQ(decimal_upper_bound(Rational(12345)), "1.3e4");
}

}  // namespace
}  // namespace nashgrid
