// Hand-checked games: every expected equilibrium below is derived in the comments from the
// indifference conditions, not copied from anywhere.
#include "nashgrid/equilibrium/vertex_enumeration.h"

#include <gtest/gtest.h>

#include "nashgrid/core/random.h"
#include "nashgrid/equilibrium/lemke_howson.h"
#include "nashgrid/equilibrium/polytope_form.h"
#include "nashgrid/equilibrium/verify.h"

namespace nashgrid {
namespace {

Bimatrix<Rational> game(int m, int n, std::vector<int> a, std::vector<int> b) {
  Bimatrix<Rational> g(m, n);
  for (std::size_t k = 0; k < a.size(); ++k) {
    g.a[k] = a[k];
    g.b[k] = b[k];
  }
  return g;
}

Bimatrix<double> to_double(const Bimatrix<Rational>& g) {
  Bimatrix<double> d(g.rows, g.cols);
  for (std::size_t k = 0; k < g.a.size(); ++k) {
    d.a[k] = g.a[k].get_d();
    d.b[k] = g.b[k].get_d();
  }
  return d;
}

std::string vec(const std::vector<Rational>& v) {
  std::string s = "(";
  for (std::size_t k = 0; k < v.size(); ++k) s += (k ? "," : "") + to_string(v[k]);
  return s + ")";
}

std::string str(const Equilibrium<Rational>& e) {
  return "x=" + vec(e.strategies[0]) + " y=" + vec(e.strategies[1]) + " u=" + vec(e.payoffs);
}

std::vector<std::string> all(const Bimatrix<Rational>& g) {
  std::vector<std::string> out;
  for (const auto& e : extreme_equilibria(g)) {
    EXPECT_TRUE(is_nash(to_normal_form(g), e.strategies)) << str(e);
    EXPECT_EQ(expected_payoffs(g, e.strategies), e.payoffs) << str(e);
    out.push_back(str(e));
  }
  return out;
}

// Every Lemke-Howson result, exact and in doubles, from every label, is one of the extreme
// equilibria.
void expect_lh_in_set(const Bimatrix<Rational>& g) {
  const auto eqs = extreme_equilibria(g);
  const auto gd = to_double(g);
  for (int k = 0; k < g.rows + g.cols; ++k) {
    const auto e = lemke_howson(g, k);
    EXPECT_TRUE(is_nash(to_normal_form(g), e.strategies)) << "label " << k;
    bool found = false;
    for (const auto& f : eqs) found = found || f.strategies == e.strategies;
    EXPECT_TRUE(found) << "label " << k << ": " << str(e);
    const auto d = lemke_howson(gd, k);
    EXPECT_TRUE(is_nash(gd, d.strategies, 1e-9)) << "label " << k;
    bool near = false;
    for (const auto& f : eqs) {
      bool same = true;
      for (int p = 0; p < 2; ++p)
        for (std::size_t a = 0; a < f.strategies[p].size(); ++a)
          same = same && std::abs(f.strategies[p][a].get_d() - d.strategies[p][a]) < 1e-9;
      near = near || same;
    }
    EXPECT_TRUE(near) << "double LH from label " << k;
  }
}

TEST(ExtremeEquilibria, MatchingPennies) {
  // A = [[1,-1],[-1,1]], B = -A. Row indifferent: y0 - y1 = -y0 + y1 -> y0 = 1/2; likewise
  // x0 = 1/2. No pure equilibrium (someone always wants to switch). Payoffs 0.
  const auto g = game(2, 2, {1, -1, -1, 1}, {-1, 1, 1, -1});
  EXPECT_EQ(all(g), (std::vector<std::string>{"x=(1/2,1/2) y=(1/2,1/2) u=(0,0)"}));
  expect_lh_in_set(g);
}

TEST(ExtremeEquilibria, PrisonersDilemma) {
  // Actions (C, D); A = [[3,0],[5,1]], B = A^T. D strictly dominates C for both (5 > 3,
  // 1 > 0), so (D, D) is the only equilibrium, paying (1, 1).
  const auto g = game(2, 2, {3, 0, 5, 1}, {3, 5, 0, 1});
  EXPECT_EQ(all(g), (std::vector<std::string>{"x=(0,1) y=(0,1) u=(1,1)"}));
  expect_lh_in_set(g);
}

TEST(ExtremeEquilibria, BattleOfTheSexes) {
  // A = [[2,0],[0,1]], B = [[1,0],[0,2]]. Pure: (0,0) pays (2,1), (1,1) pays (1,2). Mixed:
  // row indifferent when 2 y0 = y1, y = (1/3, 2/3), row gets 2/3; column indifferent when
  // x0 = 2 x1, x = (2/3, 1/3), column gets 2/3. Order: x decreasing lexicographically.
  const auto g = game(2, 2, {2, 0, 0, 1}, {1, 0, 0, 2});
  EXPECT_EQ(all(g),
            (std::vector<std::string>{"x=(1,0) y=(1,0) u=(2,1)", "x=(2/3,1/3) y=(1/3,2/3) u=(2/3,2/3)",
                                      "x=(0,1) y=(0,1) u=(1,2)"}));
  expect_lh_in_set(g);
}

TEST(ExtremeEquilibria, Coordination) {
  // A = B = I: both pure diagonal profiles (payoff 1), and the mixed (1/2,1/2) each, where
  // each action pays 1/2.
  const auto g = game(2, 2, {1, 0, 0, 1}, {1, 0, 0, 1});
  EXPECT_EQ(all(g),
            (std::vector<std::string>{"x=(1,0) y=(1,0) u=(1,1)", "x=(1/2,1/2) y=(1/2,1/2) u=(1/2,1/2)",
                                      "x=(0,1) y=(0,1) u=(1,1)"}));
  expect_lh_in_set(g);
}

TEST(ExtremeEquilibria, VonStengel3x2) {
  // von Stengel (2007) fig. 3.3: A = [[3,3],[2,5],[0,6]], B = [[3,2],[2,6],[3,1]].
  // (row 0, col 0): column 0 of A is (3,2,0), row 0 best; row 0 of B is (3,2), col 0 best.
  // x = (4/5,1/5,0), y = (2/3,1/3): Ay = (3, 4/3+5/3, 6/3) = (3,3,2); x^T B = (12/5+2/5,
  // 8/5+6/5) = (14/5,14/5). x = (0,1/3,2/3), y = (1/3,2/3): Ay = (3, 2/3+10/3, 12/3) = (3,4,4);
  // x^T B = (2/3+2, 2+2/3) = (8/3,8/3).
  const auto g = game(3, 2, {3, 3, 2, 5, 0, 6}, {3, 2, 2, 6, 3, 1});
  EXPECT_EQ(all(g),
            (std::vector<std::string>{"x=(1,0,0) y=(1,0) u=(3,3)", "x=(4/5,1/5,0) y=(2/3,1/3) u=(3,14/5)",
                                      "x=(0,1/3,2/3) y=(1/3,2/3) u=(4,8/3)"}));
  expect_lh_in_set(g);
}

TEST(ExtremeEquilibria, AllZeroGameHasEveryPureProfile) {
  // Every profile is an equilibrium; the extreme ones are the four pure profiles (a mixed x
  // with y pure is a convex combination of them).
  const auto g = game(2, 2, {0, 0, 0, 0}, {0, 0, 0, 0});
  EXPECT_EQ(all(g), (std::vector<std::string>{"x=(1,0) y=(1,0) u=(0,0)", "x=(1,0) y=(0,1) u=(0,0)",
                                              "x=(0,1) y=(1,0) u=(0,0)", "x=(0,1) y=(0,1) u=(0,0)"}));
  expect_lh_in_set(g);
  const auto g3 = game(3, 3, std::vector<int>(9, 0), std::vector<int>(9, 0));
  EXPECT_EQ(extreme_equilibria(g3).size(), 9u);
  expect_lh_in_set(g3);
}

TEST(ExtremeEquilibria, ConstantRowPlayerPayoff) {
  // A = 0 (row indifferent), B = I (column matches the row's likelier action).
  // Column: col 0 iff x0 >= 1/2. Equilibria: {x0 >= 1/2} x {col 0}, {x0 <= 1/2} x {col 1},
  // {x = (1/2,1/2)} x any y. Extreme points: (1,0)/(1,0), (1/2,1/2)/(1,0), (1/2,1/2)/(0,1),
  // (0,1)/(0,1); column payoffs 1, 1/2, 1/2, 1.
  const auto g = game(2, 2, {0, 0, 0, 0}, {1, 0, 0, 1});
  EXPECT_EQ(all(g), (std::vector<std::string>{"x=(1,0) y=(1,0) u=(0,1)", "x=(1/2,1/2) y=(1,0) u=(0,1/2)",
                                              "x=(1/2,1/2) y=(0,1) u=(0,1/2)", "x=(0,1) y=(0,1) u=(0,1)"}));
  expect_lh_in_set(g);
  // The three segments above are the maximal Nash subsets.
  const auto comps = maximal_nash_subsets(g);
  EXPECT_EQ(comps.subsets.size(), 3u);
  for (const auto& [xs, ys] : comps.subsets) EXPECT_EQ(xs.size() + ys.size(), 3u);
}

TEST(ExtremeEquilibria, DominatedActionIsNeverPlayed) {
  // Matching pennies plus a third row paying -2 to the row player whatever the column does:
  // strictly dominated, so the unique equilibrium is matching pennies' with x2 = 0.
  const auto g = game(3, 2, {1, -1, -1, 1, -2, -2}, {-1, 1, 1, -1, 0, 0});
  EXPECT_EQ(all(g), (std::vector<std::string>{"x=(1/2,1/2,0) y=(1/2,1/2) u=(0,0)"}));
  expect_lh_in_set(g);
}

TEST(ExtremeEquilibria, WeaklyDominatedTies) {
  // A = [[1,1],[1,0]], B = [[1,1],[0,1]]; x = (p, 1-p), y = (q, 1-q). Row 0 pays 1, row 1
  // pays q; column 0 pays p, column 1 pays 1. If p < 1, column 1 is the unique best reply, so
  // q = 0, so row 0 (1 > 0) is the unique best reply, p = 1: a contradiction. With p = 1 both
  // columns pay 1 and row 0 pays 1 >= q: every y. Extreme points: y = (1,0) and y = (0,1).
  const auto g = game(2, 2, {1, 1, 1, 0}, {1, 1, 0, 1});
  EXPECT_EQ(all(g), (std::vector<std::string>{"x=(1,0) y=(1,0) u=(1,1)", "x=(1,0) y=(0,1) u=(1,1)"}));
  expect_lh_in_set(g);
}

TEST(ExtremeEquilibria, DoublesAgreeOnHandGames) {
  const auto g = game(3, 2, {3, 3, 2, 5, 0, 6}, {3, 2, 2, 6, 3, 1});
  const auto d = extreme_equilibria(to_double(g));
  ASSERT_EQ(d.size(), 3u);
  EXPECT_NEAR(d[1].strategies[0][0], 0.8, 1e-12);
  EXPECT_NEAR(d[1].payoffs[1], 2.8, 1e-12);
  EXPECT_NEAR(d[2].strategies[1][1], 2.0 / 3, 1e-12);
}

TEST(ExtremeEquilibria, RejectsNonFinitePayoffs) {
  Bimatrix<double> g(2, 2);
  g.A(0, 0) = std::nan("");
  EXPECT_THROW(extreme_equilibria(g), Error);
  EXPECT_THROW(lemke_howson(g, 0), Error);
}

// The integer engines' ratio test compares the first ratio component in doubles and calls
// the exact rule only on near ties; it must pick the same row as the exact rule always. Random
// walks of pivots on polytopes of games full of ties (payoffs 1..3) and of games whose payoffs
// differ by 1 part in 10^6 (near ties in doubles), in int64 and in GMP integers.
template <class Num>
void check_ratio_tests_agree(std::uint64_t seed) {
  Rng rng(seed);
  int compared = 0, ties = 0;
  for (int trial = 0; trial < 200; ++trial) {
    const int m = 2 + static_cast<int>(rng.uniform_int(5)), n = 2 + static_cast<int>(rng.uniform_int(5));
    const bool near = trial % 2 == 1;
    std::vector<Num> a(static_cast<std::size_t>(m) * n), b(a.size());
    for (std::size_t k = 0; k < a.size(); ++k) {
      a[k] =
          near ? 1000000 + static_cast<long>(rng.uniform_int(3)) : 1 + static_cast<long>(rng.uniform_int(3));
      b[k] =
          near ? 1000000 + static_cast<long>(rng.uniform_int(3)) : 1 + static_cast<long>(rng.uniform_int(3));
    }
    detail::LexDictionary<Num> p, q;
    detail::init_polytopes(a.data(), b.data(), m, n, p, q);
    for (auto* d : {&p, &q}) {
      for (int step = 0; step < 12; ++step) {
        const int c = static_cast<int>(rng.uniform_int(static_cast<std::uint64_t>(d->cols())));
        int r = -1;
        try {
          r = d->lex_min_ratio(c);
          ASSERT_EQ(r, d->lex_min_ratio_exact(c)) << "trial " << trial << " step " << step;
          // count the tests whose first ratio component ties at the minimum (exact rule used)
          if (r >= 0) {
            const mpz_class rr(d->rhs(r)), er(d->coef(r, c));
            for (int i = 0; i < d->rows(); ++i) {
              if (i == r || d->coef(i, c) <= 0) continue;
              if (mpz_class(d->rhs(i)) * er == rr * mpz_class(d->coef(i, c))) {
                ++ties;
                break;
              }
            }
          }
          ++compared;
          if (r >= 0) d->pivot(r, c);
        } catch (const detail::IntegerOverflow&) {
          break;  // int64 ran out of range: the GMP run covers the rest
        }
      }
    }
  }
  EXPECT_GT(compared, 2000);
  EXPECT_GT(ties, 100);
}

TEST(LexDictionary, FastRatioTestAgreesWithExactRuleInt64) { check_ratio_tests_agree<std::int64_t>(41); }
TEST(LexDictionary, FastRatioTestAgreesWithExactRuleGmp) { check_ratio_tests_agree<mpz_class>(42); }

}  // namespace
}  // namespace nashgrid
