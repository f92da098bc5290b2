#include "nashgrid/analysis/certificate.h"

#include <gtest/gtest.h>

#include <cmath>

#include "nashgrid/analysis/algebraic_values.h"
#include "nashgrid/analysis/best_response.h"
#include "nashgrid/analysis/policy_evaluation.h"
#include "nashgrid/analysis/stationary_policy.h"
#include "nashgrid/analysis/test_games.h"

namespace nashgrid {
namespace {

using test_games::anti_coordination_game;
using test_games::corridor_game;
using test_games::quadratic_game;

// Both robots always move Fwd (legal action index 0).
ExactPolicy always_forward(const StochasticGame& g) {
  ExactPolicy pi(g);
  for (StateId s = 0; s < g.num_states(); ++s)
    for (int p = 0; p < 2; ++p) {
      auto st = pi.strategy(s, p);
      for (std::size_t a = 0; a < st.size(); ++a) st[a] = a == 0 ? 1 : 0;
    }
  return pi;
}

TEST(SimplestRational, FindsSmallDenominators) {
  EXPECT_EQ(simplest_rational_within(1.0 / 3, 1e-12), Rational(1, 3));
  EXPECT_EQ(simplest_rational_within(5000.0 / 67, 1e-10), Rational(5000, 67));
  EXPECT_EQ(simplest_rational_within(-0.25, 1e-12), Rational(-1, 4));
  EXPECT_EQ(simplest_rational_between(Rational(3, 10), Rational(4, 10)), Rational(1, 3));
  EXPECT_EQ(simplest_rational_between(Rational(7, 2), Rational(9, 2)), Rational(4));
  EXPECT_EQ(simplest_rational_between(Rational(-1, 2), Rational(1, 2)), Rational(0));
}

TEST(ExactEvaluation, ShortestPathOfKStepsIsWorthRTimesBetaToTheKMinusOne) {
  // Corridors of 3 cells each: both arrive on the 3rd move; rewards come with the move, so
  // the 100 of move t is discounted t-1 times: v = 100 * (99/100)^2 = 9801/100 each.
  // From (a1, b0) robot 1 needs 2 moves (v1 = 100 * 99/100 = 99) and robot 2 gets nothing
  // (the game ends before it arrives).
  auto g = corridor_game(3, 3, Rational(99, 100));
  auto v = evaluate_policy_exact(g, always_forward(g));
  StateId s0 = g.start_state();
  EXPECT_EQ(v[s0 * 2 + 0], Rational(9801, 100));
  EXPECT_EQ(v[s0 * 2 + 1], Rational(9801, 100));
  StateId s1 = *g.find_state_by_label("a1,b0");
  EXPECT_EQ(v[s1 * 2 + 0], Rational(99));
  EXPECT_EQ(v[s1 * 2 + 1], Rational(0));
  // The double evaluation agrees.
  auto vd = evaluate_policy(g, to_double(g, always_forward(g)));
  EXPECT_NEAR(vd[s0 * 2], 98.01, 1e-12);
}

TEST(ExactEvaluation, UniformPolicyOnACycleMatchesTheHandSolution) {
  // Anti-coordination, beta = 9/10, success 100, collision -1, both mix 1/2-1/2:
  // v = 1/2 * 100 + 1/2 * (-1 + 9/10 v)  =>  v (1 - 9/20) = 99/2  =>  v = 90.
  auto g = anti_coordination_game(Rational(9, 10), 100, -1);
  ExactPolicy pi(g);  // uniform
  auto v = evaluate_policy_exact(g, pi);
  EXPECT_EQ(v[0], Rational(90));
  EXPECT_EQ(v[1], Rational(90));
  EXPECT_EQ(v[2], Rational(0));  // terminal
}

TEST(Certificate, AcceptsTheMixedAndThePureEquilibria) {
  auto g = anti_coordination_game(Rational(9, 10), 100, -1);
  // Mixed: against 1/2-1/2 each action is worth 1/2*100 + 1/2*(-1 + 81) = 90 = v: no gain.
  auto c = certify_exact(g, ExactPolicy(g));
  EXPECT_EQ(c.status, Certificate::Status::kExact);
  EXPECT_EQ(c.max_gain, 0);
  // Pure (Left, Right): both get 100 at once; deviating collides: -1 + 9/10 * 100 = 89 < 100.
  ExactPolicy pure(g);
  pure.strategy(0, 0)[0] = 1, pure.strategy(0, 0)[1] = 0;
  pure.strategy(0, 1)[0] = 0, pure.strategy(0, 1)[1] = 1;
  auto cp = certify_exact(g, pure);
  EXPECT_EQ(cp.status, Certificate::Status::kExact);
  EXPECT_EQ(cp.max_gain, Rational(0));  // the equilibrium action itself gains 0
  EXPECT_EQ(cp.values[0], 100);
}

TEST(Certificate, RejectsPerturbedProfiles) {
  auto g = anti_coordination_game(Rational(9, 10), 100, -1);
  // Both play Left w.p. 3/5. Collision probability 13/25: v = 12/25*100 + 13/25(-1 + 9/10 v)
  // => v (1 - 117/250) = 48 - 13/25 => v = (1187/25) / (133/250) = 11870/133.
  // Against (3/5, 2/5), with 9/10 v = 10683/133 and -1 + 9/10 v = 10550/133:
  //   Left:  3/5 * 10550/133 + 2/5 * 100 = 11650/133, gain -220/133;
  //   Right: 3/5 * 100 + 2/5 * 10550/133 = 12200/133, gain 330/133.
  ExactPolicy pi(g);
  for (int p = 0; p < 2; ++p) pi.strategy(0, p)[0] = Rational(3, 5), pi.strategy(0, p)[1] = Rational(2, 5);
  auto c = certify_exact(g, pi);
  EXPECT_EQ(c.status, Certificate::Status::kViolated);
  EXPECT_EQ(c.values[0], Rational(11870, 133));
  EXPECT_EQ(c.max_gain, Rational(330, 133));
  EXPECT_EQ(c.worst_action, 1);
  auto gains = deviation_gains(g, pi, c.values, 0, 0);
  EXPECT_EQ(gains[0], Rational(-220, 133));
  EXPECT_EQ(gains[1], Rational(330, 133));
  // certify() starting from doubles does not "repair" a profile that is far off.
  EXPECT_EQ(certify(g, to_double(g, pi)).status, Certificate::Status::kViolated);
  // Also a pure non-equilibrium: both Left forever collides: v = -1/(1-9/10) = -10, and
  // Right pays 100 at once: gain 110.
  ExactPolicy bad(g);
  for (int p = 0; p < 2; ++p) bad.strategy(0, p)[0] = 1, bad.strategy(0, p)[1] = 0;
  auto cb = certify_exact(g, bad);
  EXPECT_EQ(cb.values[0], -10);
  EXPECT_EQ(cb.max_gain, 110);
  EXPECT_FALSE(cb.certified());
}

TEST(Certificate, RoundsADoubleProfileToTheExactOne) {
  auto g = anti_coordination_game(Rational(9, 10), 100, -1);
  StationaryPolicy pi(g);
  pi.strategy(0, 0)[0] = 0.5 + 1e-13, pi.strategy(0, 0)[1] = 0.5 - 1e-13;
  auto c = certify(g, pi);
  EXPECT_EQ(c.status, Certificate::Status::kExact);
  EXPECT_EQ(c.policy.strategy(0, 0)[0], Rational(1, 2));
}

TEST(Certificate, IrrationalFixedPointIsCertifiedApproximately) {
  // quadratic_game with beta = 1/2. Player 1 indifferent between Left and Right against y =
  // P(opponent Left): y * beta v + (1 - y) = y, and v equals Right's payoff y, so
  // beta v^2 - 2 v + 1 = 0, v = (1 - sqrt(1 - beta)) / beta = 2 - sqrt(2): irrational.
  auto g = quadratic_game(Rational(1, 2));
  const double v = 2 - std::sqrt(2.0);
  StationaryPolicy pi(g);
  for (int p = 0; p < 2; ++p) pi.strategy(0, p)[0] = v, pi.strategy(0, p)[1] = 1 - v;
  auto c = certify(g, pi);
  EXPECT_EQ(c.status, Certificate::Status::kApproximate) << c.summary(g);
  EXPECT_LT(c.epsilon.get_d(), 1e-9);
  EXPECT_GT(c.epsilon.get_d(), 0);
  EXPECT_NEAR(c.values[0].get_d(), v, 1e-9);
  // ... and the value is proven irrational in closed form: player 1's indifference system
  // [[v/2, 1, -v], [1, 0, -v], [1, 1, -1]] is singular iff v^2/2 - 2v + 1 = 0, i.e.
  // v^2 - 4v + 2 = 0, discriminant 8 = 2^2 * 2: v = 2 - sqrt(2).
  EXPECT_TRUE(c.proven_irrational);
  auto forms = algebraic_values(g, c);
  ASSERT_EQ(forms.size(), 2u);
  EXPECT_EQ(forms[0].polynomial, (std::vector<Rational>{2, -4, 1}));
  EXPECT_EQ(forms[0].closed_form, "2 - sqrt(2)");
  EXPECT_TRUE(forms[0].proven_irrational);
  EXPECT_NE(c.summary(g).find("2 - sqrt(2)"), std::string::npos) << c.summary(g);
  // A coarse version of the same profile is rejected.
  for (int p = 0; p < 2; ++p) pi.strategy(0, p)[0] = 0.55, pi.strategy(0, p)[1] = 0.45;
  EXPECT_EQ(certify(g, pi).status, Certificate::Status::kViolated);
}

TEST(AlgebraicValues, RationalMixedValueIsRecoveredExactly) {
  // The anti-coordination lower floor (beta 9/10): player 1's system [[-1 + 9v/10, 100, -v],
  // [100, -1 + 9v/10, -v], [1, 1, -1]] is singular iff (v - 90) * (9v/10 - 101) = 0 up to a
  // constant; the root near the mixed value is 90, rational. Starting from a profile that is
  // 1e-7 off, rounding alone fails, the exact route recovers (1/2, 1/2) and 90.
  auto g = anti_coordination_game(Rational(9, 10), 100, -1);
  StationaryPolicy pi(g);
  for (int p = 0; p < 2; ++p) pi.strategy(0, p)[0] = 0.5 + 1e-7, pi.strategy(0, p)[1] = 0.5 - 1e-7;
  auto c = certify(g, pi);
  EXPECT_EQ(c.status, Certificate::Status::kExact) << c.summary(g);
  EXPECT_EQ(c.values[0], 90);
  ExactPolicy half(g);
  auto forms = algebraic_values(g, certify_exact(g, half));
  ASSERT_EQ(forms.size(), 2u);
  EXPECT_TRUE(forms[0].rational);
  EXPECT_EQ(forms[0].exact, 90);
}

TEST(NashConv, ZeroOnCertifiedEquilibriaPositiveOnABadProfile) {
  auto g = corridor_game(3, 2, Rational(99, 100));
  auto fwd = to_double(g, always_forward(g));
  ASSERT_EQ(certify(g, fwd).status, Certificate::Status::kExact);
  auto nc = nash_conv(g, fwd);
  EXPECT_NEAR(nc.total, 0, 1e-9);
  // Robot 2 (corridor of 2) arrives first: 100 * 99/100 = 99 for it, 0 for robot 1.
  EXPECT_NEAR(nc.profile_value[1], 99, 1e-9);
  EXPECT_NEAR(nc.profile_value[0], 0, 1e-12);
  // Robot 2 dawdles: uniform where it can go back. Its best response is Fwd (worth 99);
  // robot 1 still cannot arrive first (3 > 2 moves) unless robot 2 stalls; gains positive.
  StationaryPolicy bad = fwd;
  for (StateId s = 0; s < g.num_states(); ++s) {
    auto st = bad.strategy(s, 1);
    if (st.size() == 2) st[0] = st[1] = 0.5;
  }
  auto nb = nash_conv(g, bad);
  EXPECT_GT(nb.gain[1], 0);
  EXPECT_NEAR(nb.best_response_value[1], 99, 1e-9);
  EXPECT_GT(nb.total, 0);
  auto br = best_response(g, bad, 1);
  EXPECT_EQ(br.best_action[g.start_state()], 0);
}

TEST(NashConv, MatchesExactDeviationGainsOnRandomProfiles) {
  // Property: for any profile, the best-response value is at least the profile's value, and
  // it is at least the value of every one-shot deviation (cross-check of two methods).
  auto g = anti_coordination_game(Rational(9, 10), 100, -1);
  for (int k = 1; k < 10; ++k) {
    ExactPolicy pi(g);
    pi.strategy(0, 0)[0] = Rational(k, 10), pi.strategy(0, 0)[1] = Rational(10 - k, 10);
    pi.strategy(0, 1)[0] = Rational(10 - k, 10), pi.strategy(0, 1)[1] = Rational(k, 10);
    auto c = certify_exact(g, pi);
    auto nc = nash_conv(g, to_double(g, pi));
    for (int p = 0; p < 2; ++p) {
      auto gains = deviation_gains(g, pi, c.values, 0, p);
      Rational best = std::max(gains[0], gains[1]);
      EXPECT_GE(nc.gain[p] + 1e-9, best.get_d());
      EXPECT_NEAR(nc.profile_value[p], c.values[p].get_d(), 1e-9);
    }
  }
}

}  // namespace
}  // namespace nashgrid
