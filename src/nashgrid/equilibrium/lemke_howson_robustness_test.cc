// Regression and property tests for the floating-point Lemke-Howson path on badly scaled and
// near-degenerate games: every label must give a profile that verifies, with each player's
// regret judged against that player's own payoff range (a tolerance relative to the largest
// range over both players would accept any strategy of a player whose payoffs are ~1e-18).
#include <gtest/gtest.h>
#include <rapidcheck.h>
#include <rapidcheck/gtest.h>

#include <algorithm>
#include <cmath>

#include "nashgrid/core/error.h"
#include "nashgrid/equilibrium/bimatrix.h"
#include "nashgrid/equilibrium/lemke_howson.h"
#include "nashgrid/equilibrium/nfg_io.h"
#include "nashgrid/equilibrium/stage_solver.h"
#include "nashgrid/equilibrium/verify.h"

namespace nashgrid {
namespace {

double range_of(const std::vector<double>& v) {
  const auto [lo, hi] = std::minmax_element(v.begin(), v.end());
  return *hi - *lo;
}

// Each player's regret within 1e-9 of its own payoff range (plus rounding of the regret sum,
// a few ulps of the payoffs' magnitude), and is_nash at that overall tolerance.
::testing::AssertionResult verifies_per_player(const Bimatrix<double>& g, const StrategyProfile<double>& s) {
  const double ra = range_of(g.a), rb = range_of(g.b);
  double mag_a = 0, mag_b = 0;
  for (double v : g.a) mag_a = std::max(mag_a, std::abs(v));
  for (double v : g.b) mag_b = std::max(mag_b, std::abs(v));
  const double tol_a = 1e-9 * (ra > 0 ? ra : 1.0) + 64 * 0x1p-52 * mag_a;
  const double tol_b = 1e-9 * (rb > 0 ? rb : 1.0) + 64 * 0x1p-52 * mag_b;
  if (!is_nash(g, s, std::max(tol_a, tol_b))) return ::testing::AssertionFailure() << "is_nash fails";
  const auto r = regrets(g, s);
  if (!(r[0] <= tol_a)) return ::testing::AssertionFailure() << "row regret " << r[0] << " > " << tol_a;
  if (!(r[1] <= tol_b)) return ::testing::AssertionFailure() << "column regret " << r[1] << " > " << tol_b;
  return ::testing::AssertionSuccess();
}

::testing::AssertionResult stage_solver_verifies(const Bimatrix<double>& g, int label) {
  StageSolver solver(SelectionRule::parse("first:" + std::to_string(label)));
  std::vector<double> payoffs(2 * g.a.size()), s(g.rows + g.cols), v(2);
  for (std::size_t k = 0; k < g.a.size(); ++k) {
    payoffs[2 * k] = g.a[k];
    payoffs[2 * k + 1] = g.b[k];
  }
  try {
    solver.solve(std::vector<int>{g.rows, g.cols}, payoffs, s, v);
  } catch (const std::exception& e) {
    return ::testing::AssertionFailure() << "StageSolver threw: " << e.what();
  }
  const StrategyProfile<double> p{{s.begin(), s.begin() + g.rows}, {s.begin() + g.rows, s.end()}};
  return verifies_per_player(g, p);
}

// Nash value iteration, sweep 39, state 725,886 of a 4x4-action grid game: the row player's
// payoffs are all 1e-20..1e-18 (its discounted future is nearly nil there), the column
// player's all ~48.9688..48.9691 with differences down to 1 ulp. The double path used to hit
// an "unbounded ray" (a column with no entry above the absolute pivot tolerance after the
// per-player rescaling to [1, 2] amplified 1-ulp differences by ~1e4) and threw instead of
// falling back to exact arithmetic. Values are the doubles as printed with %.17g.
Bimatrix<double> sweep39_game() {
  return Bimatrix<double>(
      4, 4,
      {2.5591012885519785e-20, 2.5591012885519779e-20, 2.5591012885519779e-20, 2.5591012885519779e-20,
       9.7693616904293756e-19, 7.2642485188866919e-19, 5.2274761078372951e-19, 9.7693616904293756e-19,
       2.5591012885519785e-20, 5.2274761078372951e-19, 5.2274761078372951e-19, 2.5591012885519785e-20,
       2.5591012885519785e-20, 2.5591012885519785e-20, 5.2274761078372951e-19, 2.5591012885519779e-20},
      {48.968837901265921, 48.968837901265907, 48.968837901265907, 48.968837901265914, 48.969132658162437,
       48.969141895748429, 48.969141895748514, 48.969132658162437, 48.968837901265921, 48.969141895748514,
       48.969141895748514, 48.968837901265921, 48.968837901265921, 48.968837901265907, 48.969141895748514,
       48.968837901265907});
}

TEST(LemkeHowsonRobustness, NearDegenerateTinyRowPayoffsEveryLabel) {
  const auto g = sweep39_game();
  for (int k = 0; k < 8; ++k) {
    SCOPED_TRACE(k);
    Equilibrium<double> e;
    ASSERT_NO_THROW(e = lemke_howson(g, k));
    EXPECT_TRUE(verifies_per_player(g, e.strategies));
    EXPECT_TRUE(stage_solver_verifies(g, k));
  }
}

// Random integer games in [-5, 5] with one player's payoffs multiplied by a tiny or huge
// scale and shifted: a positive affine map of one player's payoffs leaves the equilibria
// unchanged, so the solvers must still verify per player.
RC_GTEST_PROP(LemkeHowsonRobustness, OnePlayerScaledByTinyOrHugeFactor, ()) {
  const int m = *rc::gen::inRange(1, 6), n = *rc::gen::inRange(1, 6);
  const double scale = *rc::gen::element(1e-20, 1e-12, 1e12, 1e20);
  const double shift = *rc::gen::element(0.0, 1.0, 48.97, -1e6);
  const int who = *rc::gen::inRange(0, 2);
  Bimatrix<double> g(m, n);
  for (auto* v : {&g.a, &g.b})
    for (double& x : *v) x = *rc::gen::inRange(-5, 6);
  for (double& x : who == 0 ? g.a : g.b) x = x * scale + shift;
  for (int k = 0; k < m + n; ++k) {
    const auto e = lemke_howson(g, k);
    RC_ASSERT(verifies_per_player(g, e.strategies));
    RC_ASSERT(stage_solver_verifies(g, k));
  }
}

// A 6x5 game found by fuzzing near-ties (payoffs 0, 1, 2 moved by 1e-15..2e-9): from label 0
// the floating-point path revisits a basis pair and cycles. It used to run into the limit of
// 200,000 pivots (~10 ms a call, per state and sweep of value iteration) before falling back;
// cycle detection now ends it within mu + 2L pivots, and the exact path gives an equilibrium.
TEST(LemkeHowsonTermination, DoublePathCycleIsDetectedAndSolvedExactly) {
  const auto nfg = read_nfg(std::string(NASHGRID_SOURCE_DIR) + "/tests/data/nfg/lh_double_cycle.nfg");
  const auto exact = to_bimatrix(nfg);
  Bimatrix<double> g(exact.rows, exact.cols);
  for (std::size_t k = 0; k < g.a.size(); ++k) {
    g.a[k] = exact.a[k].get_d();
    g.b[k] = exact.b[k].get_d();
  }
  LemkeHowsonWorkspace ws;
  std::vector<double> x(g.rows), y(g.cols);
  EXPECT_FALSE(ws.solve(g.a, g.b, g.rows, g.cols, 0, x, y));
  EXPECT_EQ(ws.last_status(), LemkeHowsonWorkspace::Status::kCycle);
  EXPECT_LT(ws.last_pivots(), 200);
  for (int k = 0; k < g.rows + g.cols; ++k) {
    SCOPED_TRACE(k);
    ws.solve(g.a, g.b, g.rows, g.cols, k, x, y);
    EXPECT_LE(ws.last_pivots(), 50L * (g.rows + g.cols) * (g.rows + g.cols));
    const auto e = lemke_howson(g, k);
    EXPECT_TRUE(verifies_per_player(g, e.strategies));
    EXPECT_TRUE(stage_solver_verifies(g, k));
    // The exact path on the exact game reaches an equilibrium of it (checked exactly).
    const auto s = lemke_howson_exact_strategies(exact, k);
    EXPECT_TRUE(is_nash(nfg, s));
  }
}

// Near-ties at the scale of the double engine's tolerance (1e-11 of the payoff range): every
// double path ends within its limit (a cycle or the limit sends it to the exact method), and
// the stage solver's answer verifies.
RC_GTEST_PROP(LemkeHowsonTermination, NearTiesEndWithinThePivotLimit, ()) {
  const int m = *rc::gen::inRange(2, 8), n = *rc::gen::inRange(2, 8);
  const int values = *rc::gen::inRange(2, 5);
  Bimatrix<double> g(m, n);
  for (auto* v : {&g.a, &g.b})
    for (double& x : *v)
      x = *rc::gen::inRange(0, values) +
          *rc::gen::element(0.0, 1e-13, 1e-12, 3e-12, 1e-11, 1e-10, 1e-9, 1e-15) * *rc::gen::inRange(-2, 3);
  // Each player's payoff range at least 1: the verifier's sum-to-one check is relative to it.
  g.a[0] = g.b[0] = values;
  LemkeHowsonWorkspace ws;
  std::vector<double> x(m), y(n);
  for (int k = 0; k < m + n; ++k) {
    ws.solve(g.a, g.b, m, n, k, x, y);
    RC_ASSERT(ws.last_pivots() <= 50L * (m + n) * (m + n));
    const auto verified = stage_solver_verifies(g, k);
    if (!verified) RC_FAIL(std::string("label ") + std::to_string(k) + ": " + verified.message());
  }
}

}  // namespace
}  // namespace nashgrid
