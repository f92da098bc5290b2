// Regression and property tests for the correlated-equilibrium LP on the badly conditioned
// stage games of CE-Q learning: payoffs that differ by a few ulps next to payoffs of 0 and 99,
// and games whose payoffs have widely different magnitudes. Every result must be a
// distribution whose correlated regret is within 1e-7 of the payoff range, and (an optimality
// check that can fail) its objective must be at least that of every pure Nash equilibrium,
// since each pure Nash equilibrium is a correlated equilibrium.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numeric>

#include "nashgrid/core/random.h"
#include "nashgrid/equilibrium/bimatrix.h"
#include "nashgrid/equilibrium/linear_programs.h"
#include "nashgrid/equilibrium/pure.h"

namespace nashgrid {
namespace {

double range_of(const NormalFormGame<double>& g) {
  const auto [lo, hi] = std::minmax_element(g.payoffs().begin(), g.payoffs().end());
  return *hi - *lo > 0 ? *hi - *lo : 1.0;
}

double objective(const NormalFormGame<double>& g, const std::vector<double>& u, CeObjective obj, int player) {
  switch (obj) {
    case CeObjective::kUtilitarian:
      return std::accumulate(u.begin(), u.end(), 0.0);
    case CeObjective::kEgalitarian:
      return *std::min_element(u.begin(), u.end());
    case CeObjective::kRepublican:
      return *std::max_element(u.begin(), u.end());
    case CeObjective::kLibertarian:
      return u[player];
  }
  (void)g;
  return 0;
}

void check_ce(const NormalFormGame<double>& g, CeObjective obj, int player) {
  std::vector<double> d;
  ASSERT_NO_THROW(d = correlated_equilibrium(g, obj, player));
  ASSERT_EQ(d.size(), g.num_profiles());
  double sum = 0;
  for (double v : d) {
    EXPECT_GE(v, 0);
    sum += v;
  }
  EXPECT_NEAR(sum, 1, 1e-12);
  double mag = 0;
  for (double v : g.payoffs()) mag = std::max(mag, std::abs(v));
  const double scale = range_of(g), tol = 1e-7 * scale + 64 * 0x1p-52 * mag;  // + rounding of the sums
  EXPECT_LE(correlated_regret(g, d), tol);
  const double value = objective(g, expected_payoffs(g, d), obj, player);
  for (const auto& e : pure_equilibria(g))
    EXPECT_GE(value, objective(g, e.payoffs, obj, player) - tol * g.num_players());
}

// CE-Q (libertarian, player 1) on scenario paper-1, seed 2, 20000 steps: a Q-table stage game
// of 3x3 actions (payoff pairs per profile, row-major), as printed with %.17g. CLP's dual and
// then primal simplex both stopped short of proven optimality ("correlated equilibrium LP
// not solved to optimality"): payoffs 0 and 99 next to pairs differing by 6e-13.
NormalFormGame<double> paper1_ceq_l_game() {
  NormalFormGame<double> g({3, 3});
  const double v[] = {1.1446865704514957e-11,
                      74.25,
                      27.707478822164234,
                      49.134915072164247,
                      93.240833293014475,
                      93.240833293013878,
                      0,
                      99,
                      99,
                      2.4257475000000002e-11,
                      0,
                      0,
                      93.281996302508759,
                      93.286524233553024,
                      99.000000000000014,
                      0,
                      49.5,
                      0};
  std::copy(std::begin(v), std::end(v), g.payoffs().begin());
  return g;
}

TEST(CorrelatedRobustness, Paper1LibertarianQTable) {
  const auto g = paper1_ceq_l_game();
  for (int p = 0; p < 2; ++p) check_ce(g, CeObjective::kLibertarian, p);
  check_ce(g, CeObjective::kUtilitarian, 0);
  check_ce(g, CeObjective::kEgalitarian, 0);
  check_ce(g, CeObjective::kRepublican, 0);
}

// Found by the randomized test below (3,000 trials, magnitudes 1e-6..1e6). Row-major payoff
// pairs of a 2x3 game whose pure equilibrium (row 1, column 0) gives the column player 50;
// CLP's scaled dual simplex reported "optimal" at (row 0, column 2), worth 48.97 to her: a
// difference of 3e-6 of the payoff range, lost in CLP's own rescaling of the program.
TEST(CorrelatedRobustness, MixedMagnitudesLibertarian) {
  NormalFormGame<double> g({2, 3});
  const double v[] = {-300000, 48.9699999998, -0.005, -3e-6, 1e-5, 48.97, 48.97, 50, 1e-4, -1e-3, 0, 0};
  std::copy(std::begin(v), std::end(v), g.payoffs().begin());
  check_ce(g, CeObjective::kLibertarian, 1);
  const auto d = correlated_equilibrium(g, CeObjective::kLibertarian, 1);
  EXPECT_NEAR(expected_payoffs(g, d)[1], 50, 1e-6);
}

// Republican CE on a game whose payoffs are all below 1e-6: the program of the player who can
// get more must win even though the difference (2.5e-10) is below any absolute margin.
TEST(CorrelatedRobustness, RepublicanOnTinyPayoffs) {
  NormalFormGame<double> g({3, 3});
  const double v[] = {-4e-9,  -3e-7,  4.897e-11, 4.897e-11, 4.897e-11, 4.8969e-11,
                      4e-15,  3e-10,  4.897e-11, 4.897e-11, -5e-16,    4.897e-11,
                      -1e-11, -2e-14, 4.897e-11, 5e-11,     5e-12,     4.897e-11};
  std::copy(std::begin(v), std::end(v), g.payoffs().begin());
  check_ce(g, CeObjective::kRepublican, 0);
  const auto u = expected_payoffs(g, correlated_equilibrium(g, CeObjective::kRepublican));
  EXPECT_NEAR(std::max(u[0], u[1]), 3e-10, 1e-16);
}

// A common positive factor leaves the CE set and every objective's argmax unchanged, so the
// solver must work on the same game at any overall scale, and on games mixing magnitudes.
TEST(CorrelatedRobustness, RandomGamesOfWidelyDifferentMagnitudes) {
  Rng rng(20240613);
  const double scales[] = {1e-12, 1e-6, 1.0, 1e6, 1e12};
  for (int trial = 0; trial < 400; ++trial) {
    const int m = 2 + static_cast<int>(rng.uniform_int(3)), n = 2 + static_cast<int>(rng.uniform_int(3));
    NormalFormGame<double> g({m, n});
    const double common = scales[rng.uniform_int(5)];
    for (double& x : g.payoffs()) {
      // each entry: an integer in [-5, 5] times a magnitude 1e-6..1e6, plus sometimes a large
      // offset with an ulp-level perturbation (as in Q-tables of nearly equal values)
      const double mag = std::pow(10.0, static_cast<double>(rng.uniform_int(13)) - 6.0);
      x = (static_cast<double>(rng.uniform_int(11)) - 5.0) * mag;
      if (rng.uniform_int(3) == 0) x = 48.97 + x * 1e-13;
      x *= common;
    }
    SCOPED_TRACE(trial);
    for (auto obj : {CeObjective::kUtilitarian, CeObjective::kEgalitarian, CeObjective::kRepublican,
                     CeObjective::kLibertarian})
      check_ce(g, obj, static_cast<int>(rng.uniform_int(2)));
  }
}

}  // namespace
}  // namespace nashgrid
