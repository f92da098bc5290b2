// Bounds on the n-player methods (issue 10: `solve --method simpdiv` and the n-player `support`
// search had no --time-limit / --max-pivots): a deadline already passed stops each at its first
// check, a pivot or support-profile bound stops it there, the partial result is what the
// unbounded run found first, and a bound that is not reached changes nothing.
#include <gtest/gtest.h>

#include <chrono>

#include "nashgrid/core/random.h"
#include "nashgrid/equilibrium/nplayer_simpdiv.h"
#include "nashgrid/equilibrium/nplayer_solver.h"
#include "nashgrid/equilibrium/nplayer_support.h"
#include "nashgrid/equilibrium/verify.h"

namespace nashgrid {
namespace {

NormalFormGame<double> random_game(Rng& rng, std::vector<int> actions) {
  NormalFormGame<double> g(std::move(actions));
  for (double& x : g.payoffs()) x = rng.uniform01();
  return g;
}

std::string str(const std::vector<Equilibrium<double>>& eqs) {
  std::string s;
  for (const auto& e : eqs) {
    for (const auto& v : e.strategies)
      for (double x : v) s += std::to_string(x) + " ";
    s += "\n";
  }
  return s;
}

TEST(NplayerLimits, SupportSearchStopsAtItsDeadlineAndItsProfileBound) {
  Rng rng(31);
  const auto g = random_game(rng, {3, 3, 3});  // 7^3 = 343 support profiles
  SupportSearchOptions opt;
  opt.max_equilibria = 0;
  const SupportSearchResult full = support_search(g, opt);
  EXPECT_EQ(full.stopped, SupportSearchResult::Stop::kNone);
  EXPECT_EQ(full.support_profiles, 343u);
  ASSERT_GE(full.equilibria.size(), 1u);
  EXPECT_EQ(str(support_search_equilibria(g, opt)), str(full.equilibria));

  opt.deadline = std::chrono::steady_clock::now() + std::chrono::hours(1);  // not reached
  EXPECT_EQ(str(support_search(g, opt).equilibria), str(full.equilibria));

  opt.deadline = std::chrono::steady_clock::now();  // passed: stops at the first check
  const SupportSearchResult timed = support_search(g, opt);
  EXPECT_EQ(timed.stopped, SupportSearchResult::Stop::kTimeLimit);
  EXPECT_EQ(timed.support_profiles, 16u);
  EXPECT_EQ(
      str(timed.equilibria),
      str({full.equilibria.begin(), full.equilibria.begin() + static_cast<long>(timed.equilibria.size())}));

  opt.deadline = {};
  opt.max_support_profiles = 100;
  const SupportSearchResult bounded = support_search(g, opt);
  EXPECT_EQ(bounded.stopped, SupportSearchResult::Stop::kMaxSupportProfiles);
  EXPECT_EQ(bounded.support_profiles, 100u);
  opt.max_support_profiles = 343;  // exactly enough: complete
  EXPECT_EQ(support_search(g, opt).stopped, SupportSearchResult::Stop::kNone);
}

TEST(NplayerLimits, SimplicialSubdivisionStopsAtItsDeadlineAndItsPivotBound) {
  Rng rng(32);
  const auto g = random_game(rng, {4, 4, 4});
  NplayerOptions opt;
  opt.mixed_only = true;
  NplayerSolver solver;
  const NplayerResult full = solver.solve(g, opt);
  ASSERT_TRUE(full.found);
  ASSERT_GT(full.pivots, 300);
  EXPECT_FALSE(full.out_of_time);

  opt.deadline = std::chrono::steady_clock::now() + std::chrono::hours(1);  // not reached
  const NplayerResult same = solver.solve(g, opt);
  EXPECT_TRUE(same.found);
  EXPECT_EQ(same.pivots, full.pivots);
  EXPECT_EQ(same.strategies, full.strategies);

  opt.deadline = std::chrono::steady_clock::now();  // passed: no pivot is made
  const NplayerResult timed = solver.solve(g, opt);
  EXPECT_FALSE(timed.found);
  EXPECT_TRUE(timed.out_of_time);
  EXPECT_EQ(timed.pivots, 0);

  opt.deadline = {};
  opt.max_total_pivots = full.pivots / 2;
  const NplayerResult bounded = solver.solve(g, opt);
  EXPECT_FALSE(bounded.out_of_time);
  EXPECT_LE(bounded.pivots, full.pivots / 2);
  if (!bounded.found) {
    EXPECT_GT(bounded.max_regret, 0);
  }

  // One run stops inside its pivot loop at a deadline that passes while it pivots: a run
  // with a huge budget on a fine mesh, stopped after at most 256 more pivots.
  nplayer::SimplicialSubdivision simpdiv;
  std::vector<double> start(12, 0.25);
  const auto path = simpdiv.run(g, start, 1e-6, 4, 100000000, std::chrono::steady_clock::now());
  EXPECT_TRUE(path.out_of_time);
  EXPECT_FALSE(path.ended);
  EXPECT_EQ(path.pivots, 255);
}

}  // namespace
}  // namespace nashgrid
