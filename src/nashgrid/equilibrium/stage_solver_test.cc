#include "nashgrid/equilibrium/stage_solver.h"

#include <gtest/gtest.h>

#include <atomic>
#include <cstdlib>
#include <new>
#include <set>

#include "nashgrid/core/error.h"
#include "nashgrid/core/random.h"
#include "nashgrid/equilibrium/bimatrix.h"
#include "nashgrid/equilibrium/lemke_howson.h"
#include "nashgrid/equilibrium/verify.h"

// Counts allocations while `g_counting` is set, to check that the two-player path allocates
// nothing after warm-up. AddressSanitizer provides its own operator new family, and mixing a
// partial replacement with it is an alloc-dealloc mismatch, so the count (and that test) is
// left out of sanitized builds.
namespace {
std::atomic<bool> g_counting{false};
std::atomic<long> g_allocations{0};
}  // namespace
#if defined(__SANITIZE_ADDRESS__)
constexpr bool kCountingAllocations = false;
#else
constexpr bool kCountingAllocations = true;
// The replacements pair malloc with free, which GCC cannot see through.
#pragma GCC diagnostic ignored "-Wmismatched-new-delete"
void* operator new(std::size_t n) {
  if (g_counting.load(std::memory_order_relaxed)) g_allocations.fetch_add(1, std::memory_order_relaxed);
  if (void* p = std::malloc(n ? n : 1)) return p;
  throw std::bad_alloc();
}
void operator delete(void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
#endif

namespace nashgrid {
namespace {

// Interleaves row-major A and B into the [profile * 2 + player] layout.
std::vector<double> layout(const std::vector<double>& a, const std::vector<double>& b) {
  std::vector<double> p;
  for (std::size_t k = 0; k < a.size(); ++k) {
    p.push_back(a[k]);
    p.push_back(b[k]);
  }
  return p;
}

struct Result {
  std::vector<double> s, v;
};

Result solve(const std::string& rule, std::vector<int> actions, const std::vector<double>& payoffs) {
  StageSolver solver(SelectionRule::parse(rule));
  std::size_t total = 0;
  for (int k : actions) total += k;
  Result r{std::vector<double>(total), std::vector<double>(actions.size())};
  solver.solve(actions, payoffs, r.s, r.v);
  return r;
}

// Battle of the sexes A = [[2,0],[0,1]], B = [[1,0],[0,2]]; its extreme equilibria in order
// (see vertex_enumeration_test.cc): (1,0)/(1,0) paying (2,1), (2/3,1/3)/(1/3,2/3) paying
// (2/3,2/3), (0,1)/(0,1) paying (1,2).
const std::vector<double> kBos = layout({2, 0, 0, 1}, {1, 0, 0, 2});

TEST(StageSolver, SelectionRulesOnBattleOfTheSexes) {
  // welfare: sums 3, 4/3, 3 -> tie between the first and the last, the first wins.
  auto r = solve("welfare", {2, 2}, kBos);
  EXPECT_EQ(r.s, (std::vector<double>{1, 0, 1, 0}));
  EXPECT_EQ(r.v, (std::vector<double>{2, 1}));
  // maxmin: minima 1, 2/3, 1 -> the first.
  r = solve("maxmin", {2, 2}, kBos);
  EXPECT_EQ(r.s, (std::vector<double>{1, 0, 1, 0}));
  // own:1: column payoffs 1, 2/3, 2 -> the last.
  r = solve("own:1", {2, 2}, kBos);
  EXPECT_EQ(r.s, (std::vector<double>{0, 1, 0, 1}));
  EXPECT_EQ(r.v, (std::vector<double>{1, 2}));
  r = solve("own:0", {2, 2}, kBos);
  EXPECT_EQ(r.v, (std::vector<double>{2, 1}));
  EXPECT_THROW(solve("own:2", {2, 2}, kBos), Error);
}

TEST(StageSolver, FirstFromLabelIsLemkeHowson) {
  const Bimatrix<double> g(2, 2, {2, 0, 0, 1}, {1, 0, 0, 2});
  for (int k = 0; k < 6; ++k) {  // labels wrap modulo m + n = 4
    const auto r = solve("first:" + std::to_string(k), {2, 2}, kBos);
    const auto e = lemke_howson(g, k % 4);
    EXPECT_EQ(r.s, (std::vector<double>{e.strategies[0][0], e.strategies[0][1], e.strategies[1][0],
                                        e.strategies[1][1]}));
    EXPECT_NEAR(r.v[0], e.payoffs[0], 1e-15);
  }
}

TEST(StageSolver, RandomPickIsSeededAndCoversTheSet) {
  std::set<std::vector<double>> picks;
  for (std::uint64_t seed = 0; seed < 40; ++seed) {
    const auto r1 = solve("random:" + std::to_string(seed), {2, 2}, kBos);
    const auto r2 = solve("random:" + std::to_string(seed), {2, 2}, kBos);
    EXPECT_EQ(r1.s, r2.s);
    picks.insert(r1.s);
  }
  EXPECT_EQ(picks.size(), 3u);
}

TEST(StageSolver, DegenerateGamesAllRules) {
  Rng rng(7);
  for (const char* rule : {"first", "first:5", "welfare", "maxmin", "own:0", "own:1", "random:3"}) {
    // All extreme equilibria of an n x n game cost exponentially many pivots in n: the
    // enumeration rules are tested up to 8 actions, Lemke-Howson up to 16.
    const bool lh = std::string(rule).starts_with("first");
    for (int m : {1, 2, 5, lh ? 16 : 8}) {
      for (int n : {1, 3, lh ? 16 : 7}) {
        // all zero, then small integers full of ties, then a constant row player
        for (int kind = 0; kind < 3; ++kind) {
          std::vector<double> p(2 * m * n, 0.0);
          for (std::size_t k = 0; k < p.size(); ++k) {
            if (kind == 1) p[k] = static_cast<double>(rng.uniform_int(2));
            if (kind == 2) p[k] = k % 2 == 0 ? 5.0 : static_cast<double>(rng.uniform_int(3));
          }
          const auto r = solve(rule, {m, n}, p);
          NormalFormGame<double> g({m, n});
          std::copy(p.begin(), p.end(), g.payoffs().begin());
          StrategyProfile<double> s{{r.s.begin(), r.s.begin() + m}, {r.s.begin() + m, r.s.end()}};
          EXPECT_TRUE(is_nash(g, s, 1e-9)) << rule << " " << m << "x" << n << " kind " << kind;
        }
      }
    }
  }
}

TEST(StageSolver, NoAllocationAfterWarmUp) {
  if (!kCountingAllocations) GTEST_SKIP() << "allocation counting is off under AddressSanitizer";
  Rng rng(11);
  for (const char* rule : {"first:3", "welfare", "random:1"}) {
    StageSolver solver(SelectionRule::parse(rule));
    const int big = std::string(rule) == "first:3" ? 16 : 7;
    std::vector<double> s(2 * big), v(2), p(2 * big * big);
    auto fill = [&] {
      for (double& x : p) x = rng.uniform01() < 0.3 ? 0.0 : rng.uniform01();
    };
    for (int warm = 0; warm < 30; ++warm) {  // the largest size first
      fill();
      solver.solve(std::vector<int>{big, big}, p, s, v);
    }
    // Storage grows to the largest basis count met so far; warm up on games like those
    // measured (degenerate small integers) so that the measured ones fit.
    const std::vector<int> sizes{6, 6};
    std::vector<double> p6(72), s6(12);
    for (int k = 0; k < 400; ++k) {
      if (k == 200) {
        g_allocations = 0;
        g_counting = true;
      }
      for (double& x : p6) x = static_cast<double>(rng.uniform_int(3));
      solver.solve(sizes, p6, s6, v);
    }
    g_counting = false;
    EXPECT_EQ(g_allocations.load(), 0) << rule;
  }
}

TEST(StageSolver, ThreePlayersPureByRule) {
  // All three get 1 when they choose alike, else 0: the pure equilibria are (0,0,0) and
  // (1,1,1) (from any other profile some player gains 1 by joining the other two).
  std::vector<double> p;
  for (int k = 0; k < 8; ++k) {
    const int a0 = k >> 2, a1 = (k >> 1) & 1, a2 = k & 1;
    const double u = (a0 == a1 && a1 == a2) ? 1 : 0;
    p.insert(p.end(), {u, u, u});
  }
  const auto r = solve("welfare", {2, 2, 2}, p);  // a tie: the first in profile order
  EXPECT_EQ(r.s, (std::vector<double>{1, 0, 1, 0, 1, 0}));
  EXPECT_EQ(r.v, (std::vector<double>{1, 1, 1}));
}

TEST(StageSolver, ThreePlayersMixedOnly) {
  // Player 0 wants to match player 1, player 1 to match player 2, player 2 to differ from
  // player 0 (payoff 1, else 0). No pure equilibrium (the best replies cycle). Player 0 is
  // indifferent only if player 1 mixes 1/2, and so around the cycle: if anyone played pure,
  // everyone would, so the only equilibrium is all (1/2, 1/2), each player getting 1/2.
  std::vector<double> p;
  for (int k = 0; k < 8; ++k) {
    const int a0 = k >> 2, a1 = (k >> 1) & 1, a2 = k & 1;
    p.insert(p.end(), {a0 == a1 ? 1.0 : 0.0, a1 == a2 ? 1.0 : 0.0, a2 != a0 ? 1.0 : 0.0});
  }
  const auto r = solve("first", {2, 2, 2}, p);
  for (double x : r.s) EXPECT_NEAR(x, 0.5, 1e-12);
  for (double x : r.v) EXPECT_NEAR(x, 0.5, 1e-12);
}

TEST(StageSolver, ThreePlayersRandomGamesVerify) {
  Rng rng(5);
  for (int t = 0; t < 30; ++t) {
    const std::vector<int> a{2 + int(rng.uniform_int(2)), 2 + int(rng.uniform_int(2)), 2};
    NormalFormGame<double> g(a);
    for (double& x : g.payoffs()) x = rng.uniform01();
    std::vector<double> s(a[0] + a[1] + a[2]), v(3);
    StageSolver solver(SelectionRule::parse("maxmin"));
    solver.solve(a, std::vector<double>(g.payoffs().begin(), g.payoffs().end()), s, v);
    StrategyProfile<double> sp{{s.begin(), s.begin() + a[0]},
                               {s.begin() + a[0], s.begin() + a[0] + a[1]},
                               {s.begin() + a[0] + a[1], s.end()}};
    EXPECT_TRUE(is_nash(g, sp, 1e-9));
    const auto u = expected_payoffs(g, sp);
    for (int p = 0; p < 3; ++p) EXPECT_NEAR(u[p], v[p], 1e-12);
  }
}

TEST(StageSolver, RefusesNonFiniteAndBadShapes) {
  std::vector<double> p = kBos;
  p[3] = std::numeric_limits<double>::infinity();
  EXPECT_THROW(solve("first", {2, 2}, p), SolverError);
  EXPECT_THROW(solve("first", {2, 3}, kBos), Error);
}

TEST(SelectionRule, ParseAndName) {
  for (const char* s : {"first:0", "first:7", "welfare", "maxmin", "own:1", "random:42"})
    EXPECT_EQ(SelectionRule::parse(s).name(), s);
  EXPECT_EQ(SelectionRule::parse("first").name(), "first:0");
  for (const char* s : {"", "best", "own", "own:x", "first:-1", "random:", "welfare:2"})
    EXPECT_THROW(SelectionRule::parse(s), InputError) << s;
}

}  // namespace
}  // namespace nashgrid
