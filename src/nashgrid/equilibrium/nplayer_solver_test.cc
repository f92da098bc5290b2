// The n-player solver (nplayer_solver.h): the pure pass against the direct check of every
// profile, every returned profile checked by exact (rational) regret, the two-player case
// against the exact enumeration of extreme equilibria, and hand-checked games.
#include "nashgrid/equilibrium/nplayer_solver.h"

#include <gtest/gtest.h>

#include "nashgrid/core/random.h"
#include "nashgrid/equilibrium/bimatrix.h"
#include "nashgrid/equilibrium/nfg_io.h"
#include "nashgrid/equilibrium/nplayer_newton.h"
#include "nashgrid/equilibrium/nplayer_small_support.h"
#include "nashgrid/equilibrium/pure.h"
#include "nashgrid/equilibrium/verify.h"
#include "nashgrid/equilibrium/vertex_enumeration.h"

namespace nashgrid {
namespace {

// Random payoffs: uniform in [0, 1), or in {0, 1} (degenerate: ties everywhere).
NormalFormGame<double> random_game(Rng& rng, std::vector<int> actions, bool binary) {
  NormalFormGame<double> g(std::move(actions));
  for (double& x : g.payoffs()) x = binary ? static_cast<double>(rng.uniform_int(2)) : rng.uniform01();
  return g;
}

// The largest exact regret of the doubles of `s` (read as rationals, each player's scaled to
// sum to one exactly), as a double rounded up a little.
double exact_max_regret(const NormalFormGame<double>& g, const std::vector<std::vector<double>>& s) {
  const auto c = certify(to_rational(g), s);
  return c.max_regret_bound.get_d();
}

double range_of(const NormalFormGame<double>& g) {
  const auto [lo, hi] = std::minmax_element(g.payoffs().begin(), g.payoffs().end());
  return *hi - *lo > 0 ? *hi - *lo : 1.0;
}

TEST(PureEquilibriumMarks, AgreesWithTheDirectCheck) {
  Rng rng(11);
  PureEquilibriumMarks marks;
  for (int t = 0; t < 400; ++t) {
    const int n = 2 + static_cast<int>(rng.uniform_int(3));
    std::vector<int> a(n);
    for (int& k : a) k = 1 + static_cast<int>(rng.uniform_int(4));
    const auto g = random_game(rng, a, t % 2 == 0);
    const auto found = marks.find(g);
    const auto expect = pure_equilibrium_profiles(g);
    EXPECT_EQ(std::vector<std::size_t>(found.begin(), found.end()), expect) << t;
  }
}

// pure_equilibria (what `solve --method pure` prints) takes the one-pass marks now (issue 10,
// item 15b: the direct check was quadratic on m x 2 games): the same equilibria, strategies and
// payoffs as the direct check, exact (rationals) and in doubles, on tall, wide and square
// games with and without ties.
TEST(PureEquilibria, SameAsTheDirectCheckOnEveryShape) {
  Rng rng(12);
  for (int t = 0; t < 300; ++t) {
    std::vector<int> a;
    if (t % 3 == 0) {
      a = {1 + static_cast<int>(rng.uniform_int(40)), 2};  // m x 2
    } else if (t % 3 == 1) {
      a = {2, 1 + static_cast<int>(rng.uniform_int(40))};  // 2 x m
    } else {
      a.resize(2 + rng.uniform_int(3));
      for (int& k : a) k = 1 + static_cast<int>(rng.uniform_int(4));
    }
    const auto g = random_game(rng, a, t % 2 == 0);
    const auto q = to_rational(g);
    const auto expect = pure_equilibrium_profiles(q);
    const auto got = pure_equilibria(q);
    const auto got_d = pure_equilibria(g);
    ASSERT_EQ(got.size(), expect.size()) << t;
    ASSERT_EQ(got_d.size(), expect.size()) << t;
    for (std::size_t e = 0; e < expect.size(); ++e) {
      const auto prof = q.profile(expect[e]);
      for (int p = 0; p < q.num_players(); ++p) {
        std::vector<Rational> pure(q.num_actions(p), Rational(0));
        pure[prof[p]] = 1;
        EXPECT_EQ(got[e].strategies[p], pure) << t;
        EXPECT_EQ(got[e].payoffs[p], q.payoff(expect[e], p)) << t;
        EXPECT_EQ(got_d[e].payoffs[p], g.payoff(expect[e], p)) << t;
      }
    }
  }
}

TEST(NplayerSolver, MatchingCycleHasTheUniqueMixedEquilibrium) {
  // Player 0 wants to match 1, 1 to match 2, 2 to differ from 0: no pure equilibrium, and the
  // only equilibrium is everyone (1/2, 1/2) (if anyone played pure, everyone would).
  NormalFormGame<double> g({2, 2, 2});
  for (std::size_t k = 0; k < 8; ++k) {
    const auto a = g.profile(k);
    g.payoff(k, 0) = a[0] == a[1];
    g.payoff(k, 1) = a[1] == a[2];
    g.payoff(k, 2) = a[2] != a[0];
  }
  NplayerSolver solver;
  const auto r = solver.solve(g);
  ASSERT_TRUE(r.found);
  EXPECT_FALSE(r.pure);
  for (const auto& s : r.strategies)
    for (double x : s) EXPECT_NEAR(x, 0.5, 1e-12);
  const auto c = certify(to_rational(g), r.strategies);
  EXPECT_TRUE(c.exact);
  for (const auto& s : c.profile)
    for (const auto& x : s) EXPECT_EQ(x, Rational(1, 2));
}

TEST(NplayerSolver, IrrationalEquilibriumGetsAnEpsilonCertificate) {
  // A 2x2x2 game in which each player's indifference condition is bilinear in the others':
  // with u_0 = x1 x2 - 1/2 style payoffs the equilibrium solves a quadratic.
  // Player p gets 1 at (a_p = 0 and the other two both play 0), 2 at (a_p = 1 and exactly
  // one of the others plays 1) and else 0: indifference 1 * q^2 = 2 * 2 q (1 - q) with q the
  // others' probability of action 0 cannot hold at a rational q only by accident, so check
  // whatever comes out: exact certificate implies zero regret, else a small bound.
  NormalFormGame<double> g({2, 2, 2});
  for (std::size_t k = 0; k < 8; ++k) {
    const auto a = g.profile(k);
    for (int p = 0; p < 3; ++p) {
      const int o1 = a[(p + 1) % 3], o2 = a[(p + 2) % 3];
      g.payoff(k, p) = a[p] == 0 ? (o1 == 0 && o2 == 0 ? 1 : 0) : (o1 + o2 == 1 ? 2 : 0);
    }
  }
  NplayerSolver solver;
  NplayerOptions opt;
  opt.mixed_only = true;
  const auto r = solver.solve(g, opt);
  ASSERT_TRUE(r.found);
  const auto c = certify(to_rational(g), r.strategies);
  if (c.exact)
    EXPECT_EQ(c.max_regret_bound, 0);
  else
    EXPECT_LE(c.max_regret_bound.get_d(), 1e-12);
  for (const auto& s : c.profile) EXPECT_EQ(s[0] + s[1], 1);
}

TEST(NplayerSolver, RandomGamesVerifyByExactRegret) {
  Rng rng(2026);
  NplayerSolver solver;
  int mixed = 0;
  for (int t = 0; t < 600; ++t) {
    const bool four = t % 3 == 2;
    std::vector<int> a;
    if (four)
      a = {2 + int(rng.uniform_int(2)), 2 + int(rng.uniform_int(2)), 2, 2 + int(rng.uniform_int(2))};
    else
      a = {2 + int(rng.uniform_int(4)), 2 + int(rng.uniform_int(4)), 2 + int(rng.uniform_int(3))};
    const auto g = random_game(rng, a, t % 2 == 1);
    NplayerOptions opt;
    opt.mixed_only = t % 4 >= 2;      // half the games skip the pure pass
    opt.small_supports = t % 8 >= 4;  // and half of each half tries the small supports first
    const auto r = solver.solve(g, opt);
    ASSERT_TRUE(r.found) << "game " << t << "\n" << to_nfg(g);
    if (!r.pure) ++mixed;
    const double bound = exact_max_regret(g, r.strategies);
    EXPECT_LE(bound, 1e-9 * range_of(g)) << "game " << t << "\n" << to_nfg(g);
    EXPECT_TRUE(is_nash(g, r.strategies, 1e-9 * range_of(g)));
    const auto u = expected_payoffs(g, r.strategies);
    for (std::size_t p = 0; p < u.size(); ++p) EXPECT_NEAR(u[p], r.payoffs[p], 1e-12);
  }
  EXPECT_GT(mixed, 200);  // the mixed path is what this test is about
}

TEST(NplayerSolver, TwoPlayersAgreeWithTheExactEnumeration) {
  Rng rng(7);
  NplayerSolver solver;
  for (int t = 0; t < 300; ++t) {
    const bool binary = t % 2 == 1;
    const auto g = random_game(rng, {2 + int(rng.uniform_int(4)), 2 + int(rng.uniform_int(4))}, binary);
    NplayerOptions opt;
    opt.mixed_only = true;
    const auto r = solver.solve(g, opt);
    ASSERT_TRUE(r.found) << to_nfg(g);
    EXPECT_LE(exact_max_regret(g, r.strategies), 1e-9 * range_of(g)) << to_nfg(g);
    if (binary) continue;  // degenerate games have equilibria that are not extreme
    // A nondegenerate game's equilibria are isolated and all extreme: the found one is one of them.
    const auto all = extreme_equilibria(to_bimatrix(to_rational(g)));
    bool matched = false;
    for (const auto& e : all) {
      bool same = true;
      for (int p = 0; p < 2 && same; ++p)
        for (std::size_t k = 0; k < e.strategies[p].size() && same; ++k)
          same = std::abs(e.strategies[p][k].get_d() - r.strategies[p][k]) < 1e-9;
      matched = matched || same;
    }
    EXPECT_TRUE(matched) << to_nfg(g);
  }
}

TEST(NplayerSolver, GameWhoseFirstRestartsStallIsSolved) {
  // Game 330 of bench/nplayer_bench.cc's 6x6x6 pool (seed 11): the restarts from the centroid
  // reach a region of regret ~1e-4 from which finer meshes need ever more pivots; a new
  // sequence from another start (after a run spends its budget) finds an equilibrium.
  Rng rng(11);
  NormalFormGame<double> g({6, 6, 6});
  for (int k = 0; k <= 330; ++k)
    for (double& x : g.payoffs()) x = k % 2 ? static_cast<double>(rng.uniform_int(2)) : rng.uniform01();
  NplayerSolver solver;
  NplayerOptions opt;
  opt.mixed_only = true;
  const auto r = solver.solve(g, opt);
  ASSERT_TRUE(r.found) << r.max_regret;
  EXPECT_LE(exact_max_regret(g, r.strategies), 1e-9 * range_of(g));
}

// Game 59538 of the 6x6x6 pool (seed 11, uniform payoffs), once the one failure of issue 11's
// 10^5-game count: with a mixed equilibrium asked for, every restart sequence of simplicial
// subdivision spent its pivots (2 M in all, ~3-10 s) at regret ~3e-5. With the small
// supports first the solver ends at once; without them first (StageSolver, `solve --method
// simpdiv`), they are tried when the first simplicial run stalls, and it ends too.
TEST(NplayerSolver, MixedEquilibriumOfThe6x6x6FailureGame) {
  const auto g = to_double(
      read_nfg(std::string(NASHGRID_SOURCE_DIR) + "/tests/data/nfg/nplayer_6x6x6_mixed_failure.nfg"));
  NplayerSolver solver;
  for (bool small_first : {true, false}) {
    NplayerOptions opt;
    opt.mixed_only = true;
    opt.small_supports = small_first;
    const auto r = solver.solve(g, opt);
    ASSERT_TRUE(r.found) << r.max_regret;
    EXPECT_TRUE(r.small_support);
    EXPECT_EQ(r.restarts > 0, !small_first);
    EXPECT_LT(r.pivots, 100000);
    EXPECT_TRUE(is_nash(g, r.strategies, 1e-9 * range_of(g))) << r.max_regret;
    EXPECT_LE(exact_max_regret(g, r.strategies), 1e-9 * range_of(g));
    for (const auto& x : r.strategies) {
      double sum = 0;
      for (double v : x) {
        EXPECT_GE(v, 0);
        sum += v;
      }
      EXPECT_NEAR(sum, 1, 1e-12);
    }
  }
}

// The small-support pass on its own (nplayer_small_support.h).
TEST(SmallSupportSearch, MatchingCycleNeedsThreeMixers) {
  // The game of MatchingCycleHasTheUniqueMixedEquilibrium: its one equilibrium has every player
  // mixing, so only the three-mixer (quadratic) case can find it.
  NormalFormGame<double> g({2, 2, 2});
  for (std::size_t k = 0; k < 8; ++k) {
    const auto a = g.profile(k);
    g.payoff(k, 0) = a[0] == a[1];
    g.payoff(k, 1) = a[1] == a[2];
    g.payoff(k, 2) = a[2] != a[0];
  }
  nplayer::SmallSupportSearch search;
  std::vector<double> s;
  EXPECT_FALSE(search.find(g, 1e-9, 2, s));
  ASSERT_TRUE(search.find(g, 1e-9, 3, s));
  for (double x : s) EXPECT_NEAR(x, 0.5, 1e-15);
}

TEST(SmallSupportSearch, OneMixerTakesTheMiddleOfItsInterval) {
  // Player 2 gets 0 everywhere; player 0 gets 1 when a0 = a1; player 1 gets 1 at a0 = a1 = 0.
  // One mixer, in search order: player 0 never has a tie against pure (a1, a2); player 1 has
  // none against a0 = 0, but against (a0, a2) = (1, 0) both its actions pay 0. Player 0 then
  // keeps action 1 a best reply while x (player 1's probability of action 0) <= 1 - x, so
  // x in [0, 1/2], and the search takes the middle, 1/4; player 2's action 0 pays 0 like all.
  NormalFormGame<double> g({2, 2, 2});
  for (std::size_t k = 0; k < 8; ++k) {
    const auto a = g.profile(k);
    g.payoff(k, 0) = (a[0] == a[1]) ? 1 : 0;
    g.payoff(k, 1) = (a[0] == 0 && a[1] == 0) ? 1 : 0;
  }
  nplayer::SmallSupportSearch search;
  std::vector<double> s;
  ASSERT_TRUE(search.find(g, 1e-9, 1, s));
  EXPECT_EQ(s, (std::vector<double>{0, 1, 0.25, 0.75, 1, 0}));
}

TEST(SmallSupportSearch, EveryProfileFoundVerifiesExactly) {
  // Random 3- and 4-player games, half degenerate: every profile found has exact (rational)
  // regret within the tolerance, and (uniform payoffs, 3 players, 4 actions) the pass finds one
  // in most games.
  Rng rng(31);
  nplayer::SmallSupportSearch search;
  std::vector<double> s;
  int found = 0, uniform = 0, uniform_found = 0;
  for (int t = 0; t < 400; ++t) {
    const bool four = t % 4 == 3, binary = t % 2 == 1;
    const auto g = random_game(rng, four ? std::vector<int>{3, 3, 3, 3} : std::vector<int>{4, 4, 4}, binary);
    const double tol = 1e-9 * range_of(g);
    if (!binary && !four) ++uniform;
    if (!search.find(g, tol, 3, s)) continue;
    ++found;
    if (!binary && !four) ++uniform_found;
    const auto off = nplayer::action_offsets(g.num_actions());
    std::vector<std::vector<double>> prof(g.num_players());
    for (int p = 0; p < g.num_players(); ++p) prof[p].assign(s.begin() + off[p], s.begin() + off[p + 1]);
    EXPECT_LE(exact_max_regret(g, prof), tol) << "game " << t << "\n" << to_nfg(g);
    for (const auto& x : prof) {
      int played = 0;
      for (double v : x) played += v > 0;
      EXPECT_LE(played, 2);
    }
  }
  EXPECT_GT(uniform_found, uniform * 9 / 10);
  EXPECT_GT(found, 300);
}

TEST(SmallSupportSearch, TwoPlayersFindAnExtremeEquilibrium) {
  // Two players: one or two mixers, each equation linear; a nondegenerate game's found profile
  // is one of its extreme equilibria (exact enumeration).
  Rng rng(32);
  nplayer::SmallSupportSearch search;
  std::vector<double> s;
  int found = 0;
  for (int t = 0; t < 200; ++t) {
    const auto g = random_game(rng, {2 + int(rng.uniform_int(4)), 2 + int(rng.uniform_int(4))}, false);
    if (!search.find(g, 1e-9 * range_of(g), 3, s)) continue;
    ++found;
    const int m = g.num_actions(0);
    bool matched = false;
    for (const auto& e : extreme_equilibria(to_bimatrix(to_rational(g)))) {
      bool same = true;
      for (int a = 0; a < m && same; ++a) same = std::abs(e.strategies[0][a].get_d() - s[a]) < 1e-9;
      for (int b = 0; b < g.num_actions(1) && same; ++b)
        same = std::abs(e.strategies[1][b].get_d() - s[m + b]) < 1e-9;
      matched = matched || same;
    }
    EXPECT_TRUE(matched) << to_nfg(g);
  }
  EXPECT_GT(found, 20);
}

TEST(NplayerSolver, TrivialShapes) {
  NplayerSolver solver;
  NormalFormGame<double> one({1, 1, 1});
  const auto r = solver.solve(one);
  ASSERT_TRUE(r.found);
  EXPECT_TRUE(r.pure);
  NormalFormGame<double> flat({3, 1, 2});  // all payoffs 0: every profile is an equilibrium
  NplayerOptions opt;
  opt.mixed_only = true;
  const auto f = solver.solve(flat, opt);
  ASSERT_TRUE(f.found);
  EXPECT_EQ(f.max_regret, 0);
}

}  // namespace
}  // namespace nashgrid
