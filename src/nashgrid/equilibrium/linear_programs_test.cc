#include "nashgrid/equilibrium/linear_programs.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>

#include "nashgrid/core/error.h"
#include "nashgrid/core/random.h"
#include "nashgrid/equilibrium/bimatrix.h"

namespace nashgrid {
namespace {

NormalFormGame<double> bimatrix(int m, int n, std::vector<double> a, std::vector<double> b) {
  return to_normal_form(Bimatrix<double>(m, n, std::move(a), std::move(b)));
}

TEST(ZeroSum, MatchingPennies) {
  const auto g = bimatrix(2, 2, {1, -1, -1, 1}, {-1, 1, 1, -1});
  const auto s = solve_zero_sum(g);
  EXPECT_NEAR(s.value, 0, 1e-12);
  EXPECT_NEAR(s.row[0], 0.5, 1e-12);
  EXPECT_NEAR(s.col[0], 0.5, 1e-12);
}

TEST(ZeroSum, MixedValueOneSeventh) {
  // A = [[3,-1],[-2,1]]. Row x on row 0: 3x - 2(1-x) = -x + (1-x) gives x = 3/7 and the value
  // 9/7 - 8/7 = 1/7; column y on col 0: 3y - (1-y) = -2y + (1-y) gives y = 2/7.
  const auto g = bimatrix(2, 2, {3, -1, -2, 1}, {0, 0, 0, 0});
  const auto s = solve_zero_sum(g);
  EXPECT_NEAR(s.value, 1.0 / 7, 1e-12);
  EXPECT_NEAR(s.row[0], 3.0 / 7, 1e-12);
  EXPECT_NEAR(s.col[0], 2.0 / 7, 1e-12);
}

TEST(ZeroSum, SaddlePointAndRejection) {
  // A = [[1,2],[0,3]]: row 0 guarantees 1 (min of 1,2), column 0 concedes at most 1 (max of 1,0).
  const auto s = solve_zero_sum(bimatrix(2, 2, {1, 2, 0, 3}, {0, 0, 0, 0}));
  EXPECT_NEAR(s.value, 1, 1e-12);
  EXPECT_NEAR(s.row[0], 1, 1e-12);
  EXPECT_NEAR(s.col[0], 1, 1e-12);
  EXPECT_THROW(solve_zero_sum(NormalFormGame<double>({2, 2, 2})), Error);
}

// Chicken: (C,C) = (6,6), (C,D) = (2,7), (D,C) = (7,2), (D,D) = (0,0); profiles CC, CD, DC, DD.
// CE constraints (row; the column's are symmetric): told C, 1 pi_CC - 2 pi_CD <= 0; told D,
// -1 pi_DC + 2 pi_DD <= 0. Welfare 12 pi_CC + 9 (pi_CD + pi_DC): with s = pi_CD + pi_DC,
// pi_CC <= 1 - s and pi_CC <= 2 min(pi_CD, pi_DC) <= s, so welfare <= 12 - 3s with s >= 1/2:
// the maximum 10.5 needs pi = (1/2, 1/4, 1/4, 0), unique. It also maximizes the minimum
// (5.25 each: the minimum is at most half of the welfare).
const auto kChicken = bimatrix(2, 2, {6, 2, 7, 0}, {6, 7, 2, 0});

TEST(CorrelatedEquilibrium, ChickenUtilitarianAndEgalitarian) {
  for (auto obj : {CeObjective::kUtilitarian, CeObjective::kEgalitarian}) {
    const auto d = correlated_equilibrium(kChicken, obj);
    ASSERT_EQ(d.size(), 4u);
    EXPECT_NEAR(d[0], 0.5, 1e-9);
    EXPECT_NEAR(d[1], 0.25, 1e-9);
    EXPECT_NEAR(d[2], 0.25, 1e-9);
    EXPECT_NEAR(d[3], 0.0, 1e-9);
    EXPECT_LE(correlated_regret(kChicken, d), 1e-9);
  }
}

TEST(CorrelatedEquilibrium, ChickenLibertarianAndRepublican) {
  // u_0 <= 7 with equality only at pi_DC = 1, which is the pure equilibrium (D, C); for
  // player 1 likewise (C, D). Republican: both reach 7, the tie goes to player 0.
  auto d = correlated_equilibrium(kChicken, CeObjective::kLibertarian, 0);
  EXPECT_NEAR(d[2], 1.0, 1e-9);
  d = correlated_equilibrium(kChicken, CeObjective::kLibertarian, 1);
  EXPECT_NEAR(d[1], 1.0, 1e-9);
  d = correlated_equilibrium(kChicken, CeObjective::kRepublican);
  EXPECT_NEAR(d[2], 1.0, 1e-9);
  EXPECT_THROW(correlated_equilibrium(kChicken, CeObjective::kLibertarian, 2), Error);
}

TEST(CorrelatedEquilibrium, CoarseIsWeakerOnRandomThreePlayerGames) {
  Rng rng(3);
  for (int t = 0; t < 10; ++t) {
    NormalFormGame<double> g({3, 2, 2});
    for (double& v : g.payoffs()) v = std::floor(rng.uniform01() * 5);
    for (auto obj : {CeObjective::kUtilitarian, CeObjective::kEgalitarian, CeObjective::kRepublican,
                     CeObjective::kLibertarian}) {
      const auto ce = correlated_equilibrium(g, obj, 1);
      const auto cce = coarse_correlated_equilibrium(g, obj, 1);
      double s = 0;
      for (double v : ce) {
        EXPECT_GE(v, 0.0);
        s += v;
      }
      EXPECT_NEAR(s, 1.0, 1e-12);
      EXPECT_LE(correlated_regret(g, ce), 1e-7);
      EXPECT_LE(coarse_correlated_regret(g, ce), 1e-7);  // every CE is a CCE
      EXPECT_LE(coarse_correlated_regret(g, cce), 1e-7);
      if (obj == CeObjective::kUtilitarian) {  // a larger feasible set: at least the welfare
        const auto u = expected_payoffs(g, ce), w = expected_payoffs(g, cce);
        EXPECT_GE(w[0] + w[1] + w[2], u[0] + u[1] + u[2] - 1e-7);
      }
    }
  }
}

TEST(CorrelatedEquilibrium, RandomSixBySixGamesPassTheirOwnCheck) {
  // Regression: with CLP's default tolerance (1e-7) the clipped solution of some random 6x6
  // games failed the regret check at 1e-7 and the solver threw.
  Rng rng(4);
  for (int t = 0; t < 60; ++t) {
    NormalFormGame<double> g({6, 6});
    for (double& v : g.payoffs()) v = rng.uniform01();
    const auto d = correlated_equilibrium(g, t % 2 ? CeObjective::kEgalitarian : CeObjective::kUtilitarian);
    EXPECT_LE(correlated_regret(g, d), 1e-7);
    const auto z = solve_zero_sum(g);
    EXPECT_EQ(z.row.size(), 6u);
    EXPECT_GE(z.value, 0.0);  // payoffs in [0, 1)
  }
}

// The programs run on copies of one untouched CLP model (faster than a new model each);
// the solutions must be the very bits a new model gives, tie-breaks included, on games with
// many optimal correlated equilibria (small integer payoffs), on Q-table-like games whose
// payoffs differ by a few ulps, and on games of three players, for every objective and for
// the zero-sum and coalition programs.
TEST(CorrelatedEquilibrium, CopiedModelSolvesBitForBitAsANewOne) {
  Rng rng(16);
  const auto same_bits = [](const std::vector<double>& a, const std::vector<double>& b) {
    // (memcmp of two empty vectors would pass null pointers: UBSan says so)
    return a.size() == b.size() &&
           (a.empty() || std::memcmp(a.data(), b.data(), a.size() * sizeof(double)) == 0);
  };
  int programs = 0;
  for (int t = 0; t < 150; ++t) {
    std::vector<int> shape;
    if (t % 5 == 4)
      shape = {2 + static_cast<int>(rng.uniform_int(2)), 2 + static_cast<int>(rng.uniform_int(2)), 2};
    else
      shape = {2 + static_cast<int>(rng.uniform_int(5)), 2 + static_cast<int>(rng.uniform_int(5))};
    NormalFormGame<double> g(shape);
    const int kind = t % 3;
    for (double& v : g.payoffs()) {
      if (kind == 0) v = std::floor(rng.uniform01() * 4);                            // many ties
      if (kind == 1) v = 98.01 + static_cast<double>(rng.uniform_int(5)) * 0x1p-46;  // ulps apart
      if (kind == 2) v = rng.uniform01() * 100 - 1;
    }
    for (bool coarse : {false, true})
      for (auto obj : {CeObjective::kUtilitarian, CeObjective::kEgalitarian, CeObjective::kRepublican,
                       CeObjective::kLibertarian}) {
        const int player = static_cast<int>(rng.uniform_int(shape.size()));
        const auto solve = [&] {
          return coarse ? coarse_correlated_equilibrium(g, obj, player)
                        : correlated_equilibrium(g, obj, player);
        };
        detail::use_new_clp_models(true);
        const auto fresh = solve();
        detail::use_new_clp_models(false);
        const auto copied = solve();
        EXPECT_TRUE(same_bits(fresh, copied)) << "game " << t << " objective " << static_cast<int>(obj);
        ++programs;
      }
    if (shape.size() == 2) {
      // Both programs' results as one vector, or empty when the solver refused (the same
      // refusal is expected from both models).
      const auto zero_sum = [&] {
        std::vector<double> out;
        try {
          const auto z = solve_zero_sum(g);
          const auto c = coalition_maximin(g, 1);
          out = z.row;
          out.insert(out.end(), z.col.begin(), z.col.end());
          out.insert(out.end(), c.strategy.begin(), c.strategy.end());
          out.push_back(z.value);
          out.push_back(c.value);
        } catch (const SolverError&) {
        }
        return out;
      };
      detail::use_new_clp_models(true);
      const auto fresh = zero_sum();
      detail::use_new_clp_models(false);
      EXPECT_TRUE(same_bits(fresh, zero_sum())) << "zero-sum, game " << t;
    }
  }
  EXPECT_EQ(programs, 150 * 8);
}

}  // namespace
}  // namespace nashgrid
