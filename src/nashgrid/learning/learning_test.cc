#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <limits>
#include <numeric>

#include "nashgrid/core/error.h"
#include "nashgrid/equilibrium/linear_programs.h"
#include "nashgrid/equilibrium/pure.h"
#include "nashgrid/equilibrium/verify.h"
#include "nashgrid/game/environment.h"
#include "nashgrid/learning/joint_action_learner.h"
#include "nashgrid/learning/learner.h"
#include "nashgrid/learning/own_action_learner.h"

namespace nashgrid {
namespace {

// A repeated two-player matrix game in one recurrent state "s": every joint action pays
// `rewards[joint]` and returns to s, discounted by beta; there is no terminal state.
StochasticGame repeated_game(int m1, int m2, const std::vector<std::pair<int, int>>& rewards, Rational beta) {
  std::vector<std::string> names;
  for (int a = 0; a < std::max(m1, m2); ++a) names.push_back("a" + std::to_string(a));
  StochasticGameBuilder b(2, names, {"s"}, beta);
  int pos[2] = {0, 0};
  std::vector<std::uint8_t> l1, l2;
  for (int a = 0; a < m1; ++a) l1.push_back(static_cast<std::uint8_t>(a));
  for (int a = 0; a < m2; ++a) l2.push_back(static_cast<std::uint8_t>(a));
  StateId s = b.add_state(pos, false, {l1, l2});
  b.set_start(s);
  for (int j = 0; j < m1 * m2; ++j)
    b.add_outcome(s, j, s, 1, {Rational(rewards[j].first), Rational(rewards[j].second)});
  return b.build();
}

// Plays `steps` steps of uniform exploration (every robot uniform over its actions) in a
// one-state game and feeds the learner.
void explore(Learner& learner, const StochasticGame& g, std::int64_t steps, std::uint64_t seed) {
  Rng rng(seed);
  StateId s = g.start_state();
  for (std::int64_t t = 0; t < steps; ++t) {
    int joint = static_cast<int>(rng.uniform_int(g.num_joint_actions(s)));
    const Transition& tr = sample_transition(g, s, joint, rng);
    learner.update(s, joint, g.outcome_kind(tr.kind).reward, tr.next);
    s = g.is_terminal(tr.next) ? g.start_state() : tr.next;
  }
}

TEST(LearningRate, ParsesTheThreeSchedules) {
  EXPECT_DOUBLE_EQ(LearningRate::parse("visits")(4), 0.25);
  EXPECT_DOUBLE_EQ(LearningRate::parse("constant:0.1")(1000), 0.1);
  // poly:0.5,0.5... is refused (W must exceed 1/2); 0.5 / 4^0.75 = 0.5 / 2.828... .
  EXPECT_DOUBLE_EQ(LearningRate::parse("poly:0.5,0.75")(4), 0.5 / std::pow(4.0, 0.75));
  EXPECT_THROW(LearningRate::parse("poly:0.5,0.5"), InputError);
  EXPECT_THROW(LearningRate::parse("constant:2"), InputError);
  EXPECT_THROW(LearningRate::parse("fast"), InputError);
  EXPECT_EQ(LearningRate::parse("constant:0.25").name(), "constant:0.25");
}

TEST(StateIo, DoublesRoundTripBitForBit) {
  StateWriter w;
  std::vector<double> v{0.1, -0.0, 1e-310, std::nextafter(1.0, 2.0), 97.02990000000001, std::nan("")};
  w.tag("x");
  w.f64s(v);
  w.u64(~std::uint64_t{0});
  w.i64(-5);
  StateReader r(w.bytes(), "t");
  r.tag("x");
  auto back = r.f64s();
  ASSERT_EQ(back.size(), v.size());
  for (std::size_t i = 0; i + 1 < v.size(); ++i) {
    EXPECT_EQ(std::signbit(back[i]), std::signbit(v[i]));
    EXPECT_EQ(back[i], v[i]);
  }
  EXPECT_TRUE(std::isnan(back.back()));
  EXPECT_EQ(r.u64(), ~std::uint64_t{0});
  EXPECT_EQ(r.i64(), -5);
  EXPECT_TRUE(r.at_end());
  StateReader bad("#y 1", "f.ckpt");
  EXPECT_THROW(bad.tag("x"), InputError);
}

// A learned table is never NaN or infinite, nor a policy outside [0, 1]: such a checkpoint is
// damaged and refused at load, before a stage solver meets it (found by fuzz_checkpoint: a NaN
// in Nash-Q's table ended in "StageSolver: payoff is not finite" after the resume).
TEST(StateIo, TablesOfLearnedNumbersRefuseWhatNoRunWrites) {
  for (double bad : {std::nan(""), HUGE_VAL, -HUGE_VAL}) {
    StateWriter w;
    w.tag("q");
    w.f64s(std::vector<double>{1.5, bad, 0});
    StateReader r(w.bytes(), "f.ckpt");
    r.tag("q");
    std::vector<double> v(3);
    EXPECT_THROW(r.finite_f64s(v, "q"), InputError);
  }
  for (double p : {-0.5, 1.5}) {
    StateWriter w;
    w.tag("pi");
    w.f64s(std::vector<double>{p, 0.5});
    StateReader r(w.bytes(), "f.ckpt");
    r.tag("pi");
    std::vector<double> v(2);
    EXPECT_THROW(r.finite_f64s(v, "pi", true), InputError);
  }
  StateWriter w;
  w.tag("pi");
  w.f64s(std::vector<double>{0.25, 0.75, 0, 1});
  StateReader r(w.bytes(), "f.ckpt");
  r.tag("pi");
  std::vector<double> v(4);
  r.finite_f64s(v, "pi", true);
  EXPECT_EQ(v[1], 0.75);
}

// The binary format's integers (varints, zigzag for signed ones) at their edges, items spread
// over several blocks, and the checksum: every change of one byte of a block is refused.
TEST(StateIo, IntegersAtTheirEdgesAndEveryDamagedByteIsRefused) {
  const std::vector<std::uint64_t> us{
      0, 1, 127, 128, 16383, 16384, ~std::uint64_t{0} >> 1, ~std::uint64_t{0}};
  const std::vector<std::int64_t> is{
      0, -1, 1, -64, 64, std::numeric_limits<std::int64_t>::min(), std::numeric_limits<std::int64_t>::max()};
  StateWriter a, b;
  a.tag("u");
  for (auto u : us) a.u64(u);
  b.tag("i");
  for (auto i : is) b.i64(i);
  b.str("two words");
  b.u64s(us);
  const std::string bytes = a.bytes() + b.bytes();
  StateReader r(bytes, "t");
  r.tag("u");
  for (auto u : us) EXPECT_EQ(r.u64(), u);
  EXPECT_FALSE(r.at_end());
  r.tag("i");
  for (auto i : is) EXPECT_EQ(r.i64(), i);
  EXPECT_EQ(r.str(), "two words");
  std::vector<std::uint64_t> back(us.size());
  r.u64s(back);
  EXPECT_EQ(back, us);
  EXPECT_TRUE(r.at_end());
  const std::string one = a.bytes();
  for (std::size_t i = 0; i < one.size(); ++i)
    for (int bit = 0; bit < 8; ++bit) {
      std::string damaged = one;
      damaged[i] = static_cast<char>(damaged[i] ^ (1 << bit));
      StateReader d(damaged, "d.ckpt");
      bool refused = false;
      try {
        d.tag("u");
        for (std::size_t k = 0; k < us.size(); ++k) d.u64();
      } catch (const InputError& e) {
        refused = std::string(e.what()).starts_with("d.ckpt: byte 0: ");
      }
      EXPECT_TRUE(refused) << "byte " << i << " bit " << bit;
    }
}

TEST(Algorithms, NamesRoundTrip) {
  for (auto name : {"nashq", "iql", "friend", "foe", "ceq-u", "ceq-e", "ceq-r", "ceq-l", "wolf"})
    EXPECT_EQ(algorithm_name(parse_algorithm(name)), name);
  EXPECT_THROW(parse_algorithm("nash"), InputError);
}

TEST(JointActions, LocalActionDecodesRowMajor) {
  auto g = repeated_game(3, 2, std::vector<std::pair<int, int>>(6, {0, 0}), Rational(1, 2));
  // joint = a1 * 2 + a2.
  EXPECT_EQ(local_action(g, 0, 5, 0), 2);
  EXPECT_EQ(local_action(g, 0, 5, 1), 1);
  EXPECT_EQ(local_action(g, 0, 2, 0), 1);
  EXPECT_EQ(local_action(g, 0, 2, 1), 0);
}

// Prisoner's dilemma repeated in one state with beta = 1/2; rewards (C,C) 3,3; (C,D) 0,5;
// (D,C) 5,0; (D,D) 1,1. Adding beta V(s) to every entry of a player's payoffs keeps D
// strictly dominant, so the stage equilibrium is (D, D) and V = 1 + V/2, V = 2 for both.
// Hence Q*(C,C) = 3 + 1 = 4, Q*(C,D) = (0 + 1, 5 + 1) = (1, 6), Q*(D,C) = (6, 1),
// Q*(D,D) = (2, 2).
TEST(NashQ, RepeatedPrisonersDilemmaConvergesToTheStageValues) {
  auto g = repeated_game(2, 2, {{3, 3}, {0, 5}, {5, 0}, {1, 1}}, Rational(1, 2));
  LearnerOptions o;
  auto learner = make_learner(g, o);
  explore(*learner, g, 40000, 7);
  const double expected[4][2] = {{4, 4}, {1, 6}, {6, 1}, {2, 2}};
  // Measured: largest error 0.0113 after 40000 steps (each entry ~10^4 visits). With 1/n
  // rates the bootstrapped error shrinks only like n^-(1 - beta) = n^-1/2, hence 0.03.
  for (int j = 0; j < 4; ++j)
    for (int p = 0; p < 2; ++p) EXPECT_NEAR(learner->q(0, j, p), expected[j][p], 0.03) << j << "," << p;
  auto* jl = dynamic_cast<JointActionLearner*>(learner.get());
  ASSERT_NE(jl, nullptr);
  EXPECT_NEAR(jl->stage_values(0)[0], 2, 0.03);
  EXPECT_NEAR(jl->stage_values(0)[1], 2, 0.03);
  std::vector<double> sigma(4);
  learner->stage_strategies(0, sigma);
  EXPECT_EQ(sigma, (std::vector<double>{0, 1, 0, 1}));
}

// Matching pennies repeated with beta = 1/2: row wins 1 on equal actions, column wins on
// different ones. The stage game Q = r + beta V is r shifted by a constant per player, so
// its only equilibrium is (1/2, 1/2) for both, and V^1 = 0 + V^1 / 2 gives V = (0, 0);
// Q* = r + 0. NashQ must use the *expected* payoff of the mixed equilibrium: a sampled
// pure payoff would be +-1 and the table would not settle.
TEST(NashQ, RepeatedMatchingPenniesLearnsTheMixedValue) {
  auto g = repeated_game(2, 2, {{1, -1}, {-1, 1}, {-1, 1}, {1, -1}}, Rational(1, 2));
  auto learner = make_learner(g, {});
  explore(*learner, g, 40000, 11);
  const double expected[4][2] = {{1, -1}, {-1, 1}, {-1, 1}, {1, -1}};
  for (int j = 0; j < 4; ++j)
    for (int p = 0; p < 2; ++p) EXPECT_NEAR(learner->q(0, j, p), expected[j][p], 2e-2);
  std::vector<double> sigma(4);
  learner->stage_strategies(0, sigma);
  for (double x : sigma) EXPECT_NEAR(x, 0.5, 2e-2);
}

// A one-shot game (each round ends the episode): with the default 1/n rate the first update
// of an entry copies the reward (alpha = 1) and later ones keep it, so Q = r exactly.
TEST(NashQ, OneShotGameCopiesRewardsExactly) {
  StochasticGameBuilder b(2, {"x", "y"}, {"s", "t"}, Rational(9, 10));
  int s[2] = {0, 0}, t[2] = {1, 1};
  StateId ss = b.add_state(s, false, {{0, 1}, {0, 1}});
  StateId tt = b.add_state(t, true, {});
  b.set_start(ss);
  const int r[4][2] = {{2, 1}, {0, 0}, {0, 0}, {1, 2}};  // battle of the sexes
  for (int j = 0; j < 4; ++j) b.add_outcome(ss, j, tt, 1, {Rational(r[j][0]), Rational(r[j][1])});
  auto g = b.build();
  auto learner = make_learner(g, {});
  explore(*learner, g, 400, 3);
  for (int j = 0; j < 4; ++j)
    for (int p = 0; p < 2; ++p) EXPECT_EQ(learner->q(0, j, p), r[j][p]);
  for (int j = 0; j < 4; ++j) EXPECT_GT(learner->visits(0, j), 0u);
}

// Independent Q on the repeated prisoner's dilemma: each agent's own-action values depend
// on how the other plays; under uniform exploration of the other, Q^1(C) = 1.5 + beta V,
// Q^1(D) = 3 + beta V with V = max = 3 + V/2, V = 6: Q^1(C) = 4.5, Q^1(D) = 6.
TEST(IndependentQ, LearnsOwnActionValuesAgainstAUniformOpponent) {
  auto g = repeated_game(2, 2, {{3, 3}, {0, 5}, {5, 0}, {1, 1}}, Rational(1, 2));
  LearnerOptions o;
  o.algorithm = Algorithm::kIndependentQ;
  auto learner = make_learner(g, o);
  EXPECT_FALSE(learner->joint_action_values());
  explore(*learner, g, 100000, 5);
  // Q^1(s, C) is read through any joint action with a_1 = C (joints 0 and 1).
  EXPECT_NEAR(learner->q(0, 0, 0), 4.5, 0.1);
  EXPECT_NEAR(learner->q(0, 1, 0), 4.5, 0.1);
  EXPECT_NEAR(learner->q(0, 2, 0), 6.0, 0.1);
  EXPECT_NEAR(learner->q(0, 1, 1), 6.0, 0.1);  // player 2 defects in joint (C, D)
  Rng rng(1);
  EXPECT_EQ(learner->exploit(0, rng), 3);  // both defect
}

// Friend-Q on a coordination game: (a0,a0) pays 2 to both, (a1,a1) pays 1, others 0; one
// shot. Each agent's best joint action is (a0, a0), so both play a0 and V = (2, 2).
TEST(FriendQ, CoordinatesOnTheBestJointAction) {
  StochasticGameBuilder b(2, {"a0", "a1"}, {"s", "t"}, Rational(9, 10));
  int s[2] = {0, 0}, t[2] = {1, 1};
  StateId ss = b.add_state(s, false, {{0, 1}, {0, 1}});
  StateId tt = b.add_state(t, true, {});
  b.set_start(ss);
  const int r[4] = {2, 0, 0, 1};
  for (int j = 0; j < 4; ++j) b.add_outcome(ss, j, tt, 1, {Rational(r[j]), Rational(r[j])});
  auto g = b.build();
  LearnerOptions o;
  o.algorithm = Algorithm::kFriendQ;
  auto learner = make_learner(g, o);
  explore(*learner, g, 200, 2);
  Rng rng(0);
  EXPECT_EQ(learner->exploit(0, rng), 0);
  auto* jl = dynamic_cast<JointActionLearner*>(learner.get());
  EXPECT_EQ(jl->stage_values(0)[0], 2);
  EXPECT_EQ(jl->stage_values(0)[1], 2);
}

// WoLF-PHC in self-play on repeated matching pennies: Bowling & Veloso (2002, Fig. 5) show
// the policies spiral into the mixed equilibrium (1/2, 1/2). Here with 1/n rates, beta = 0,
// and the agents acting on their own policies.
TEST(WolfPhc, SelfPlayOnMatchingPenniesApproachesTheMixedEquilibrium) {
  auto g = repeated_game(2, 2, {{1, -1}, {-1, 1}, {-1, 1}, {1, -1}}, Rational(0));
  LearnerOptions o;
  o.algorithm = Algorithm::kWolfPhc;
  o.alpha = LearningRate::parse("constant:0.1");
  o.wolf_delta_win = 0.0005;
  o.wolf_delta_lose = 0.002;
  auto learner = make_learner(g, o);
  Rng rng(9);
  double avg = 0;
  const int kSteps = 200000;
  for (int t = 0; t < kSteps; ++t) {
    int joint = learner->exploit(0, rng);
    learner->update(0, joint, g.outcome_kind(g.transitions(0, joint)[0].kind).reward, 0);
    if (t >= kSteps / 2) {
      std::vector<double> sigma(4);
      learner->stage_strategies(0, sigma);
      avg += sigma[0];
    }
  }
  avg /= kSteps / 2;
  // Measured: the row player's mean probability of a0 over the second half is 0.50 +- 0.02.
  EXPECT_NEAR(avg, 0.5, 0.05);
  std::vector<double> sigma(4);
  learner->stage_strategies(0, sigma);
  EXPECT_NEAR(sigma[0] + sigma[1], 1.0, 1e-12);
  EXPECT_NEAR(sigma[2] + sigma[3], 1.0, 1e-12);
}

// Every algorithm: save, load into a fresh learner, and both continue identically.
TEST(Learners, SaveAndLoadContinueIdentically) {
  auto g = repeated_game(2, 3, {{3, 1}, {0, 2}, {1, 1}, {2, 0}, {1, 3}, {0, 0}}, Rational(1, 2));
  for (auto algo : {Algorithm::kNashQ, Algorithm::kIndependentQ, Algorithm::kFriendQ, Algorithm::kWolfPhc,
                    Algorithm::kFoeQ, Algorithm::kCeqUtilitarian, Algorithm::kCeqEgalitarian,
                    Algorithm::kCeqRepublican, Algorithm::kCeqLibertarian}) {
    LearnerOptions o;
    o.algorithm = algo;
    auto a = make_learner(g, o);
    explore(*a, g, 120, 1);
    StateWriter w;
    a->save(w);
    auto b = make_learner(g, o);
    StateReader r(w.bytes(), "mem");
    b->load(r);
    EXPECT_TRUE(r.at_end());
    Rng ra(4), rb(4);
    for (int t = 0; t < 80; ++t) {
      int ja = a->exploit(0, ra), jb = b->exploit(0, rb);
      ASSERT_EQ(ja, jb) << algorithm_name(algo);
      auto rew = g.outcome_kind(g.transitions(0, ja)[0].kind).reward;
      a->update(0, ja, rew, 0);
      b->update(0, jb, rew, 0);
    }
    for (int j = 0; j < 6; ++j)
      for (int p = 0; p < 2; ++p) EXPECT_EQ(a->q(0, j, p), b->q(0, j, p)) << algorithm_name(algo);
  }
}

// A one-shot game: `rewards[joint]` then the terminal state (so Q = r after one visit each).
StochasticGame one_shot_game(int m1, int m2, const std::vector<std::pair<int, int>>& rewards) {
  StochasticGameBuilder b(2, {"a0", "a1", "a2"}, {"s", "t"}, Rational(9, 10));
  int s[2] = {0, 0}, t[2] = {1, 1};
  std::vector<std::uint8_t> l1, l2;
  for (int a = 0; a < m1; ++a) l1.push_back(static_cast<std::uint8_t>(a));
  for (int a = 0; a < m2; ++a) l2.push_back(static_cast<std::uint8_t>(a));
  StateId ss = b.add_state(s, false, {l1, l2});
  StateId tt = b.add_state(t, true, {});
  b.set_start(ss);
  for (int j = 0; j < m1 * m2; ++j)
    b.add_outcome(ss, j, tt, 1, {Rational(rewards[j].first), Rational(rewards[j].second)});
  return b.build();
}

std::span<const double> values_of(Learner& l) { return dynamic_cast<JointActionLearner&>(l).stage_values(0); }

// Foe-Q on the zero-sum game A = [[2, -1], [-1, 1]] (player 2 gets -A): the row player's
// maximin mixes p on a0 with 2p - (1 - p) = -p + (1 - p), p = 2/5, value 2(2/5) - 3/5 = 1/5;
// player 2's maximin value is -1/5, with q on a0: -2q + (1 - q) = q - (1 - q), q = 2/5.
TEST(FoeQ, PlaysMaximinAndBacksUpTheMinimaxValue) {
  auto g = one_shot_game(2, 2, {{2, -2}, {-1, 1}, {-1, 1}, {1, -1}});
  LearnerOptions o;
  o.algorithm = Algorithm::kFoeQ;
  auto learner = make_learner(g, o);
  explore(*learner, g, 200, 1);
  EXPECT_NEAR(values_of(*learner)[0], 0.2, 1e-9);
  EXPECT_NEAR(values_of(*learner)[1], -0.2, 1e-9);
  std::vector<double> sigma(4);
  learner->stage_strategies(0, sigma);
  EXPECT_NEAR(sigma[0], 0.4, 1e-9);
  EXPECT_NEAR(sigma[2], 0.4, 1e-9);
}

// A table met in a Foe-Q run on paper-1 (state 49, player 2) on which the LP's own check
// refuses its answer: A = [[24.75, 0, 0], [-1.3e-18, 0, -1], [0, -1, 0]]. Row a0 guarantees
// min(24.75, 0, 0) = 0 and columns a1, a2 hold every row to <= 0, so the value is 0 and a0
// is the maximin strategy.
TEST(FoeQ, SolvesATableTheLpRefuses) {
  const double tiny = -0x1.7e55146be67cdp-60;
  const double a[9] = {24.75, 0, 0, tiny, 0, -1, 0, -1, 0};
  StochasticGameBuilder b(2, {"a0", "a1", "a2"}, {"s", "t"}, Rational(9, 10));
  int s[2] = {0, 0}, t[2] = {1, 1};
  StateId ss = b.add_state(s, false, {{0, 1, 2}, {0, 1, 2}});
  StateId tt = b.add_state(t, true, {});
  b.set_start(ss);
  for (int j = 0; j < 9; ++j) b.add_outcome(ss, j, tt, 1, {Rational(a[j]), Rational(-a[j])});
  auto g = b.build();
  LearnerOptions o;
  o.algorithm = Algorithm::kFoeQ;
  auto learner = make_learner(g, o);
  // One update per joint action with alpha = 1 copies the table exactly.
  for (int j = 0; j < 9; ++j) learner->update(0, j, g.outcome_kind(g.transitions(0, j)[0].kind).reward, 1);
  for (int j = 0; j < 9; ++j) ASSERT_EQ(learner->q(0, j, 0), a[j]);
  EXPECT_NEAR(values_of(*learner)[0], 0, 1e-12);
  std::vector<double> sigma(6);
  learner->stage_strategies(0, sigma);
  EXPECT_NEAR(sigma[0], 1, 1e-9);
}

// Cross-check of two independent methods: Foe-Q's values (Lemke-Howson on (A, -A)) equal the
// linear program's minimax values on random tables, for both players, and its strategies
// guarantee them.
TEST(FoeQ, ValuesAgreeWithTheLinearProgramOnRandomTables) {
  Rng rng(77);
  int compared = 0;
  for (int trial = 0; trial < 60; ++trial) {
    const int m1 = 2 + static_cast<int>(rng.uniform_int(2)), m2 = 2 + static_cast<int>(rng.uniform_int(2));
    std::vector<std::pair<int, int>> rew;
    for (int j = 0; j < m1 * m2; ++j)
      rew.push_back({static_cast<int>(rng.uniform_int(21)) - 10, static_cast<int>(rng.uniform_int(21)) - 10});
    auto g = one_shot_game(m1, m2, rew);
    LearnerOptions o;
    o.algorithm = Algorithm::kFoeQ;
    auto learner = make_learner(g, o);
    for (int j = 0; j < m1 * m2; ++j)
      learner->update(0, j, g.outcome_kind(g.transitions(0, j)[0].kind).reward, 1);
    std::vector<double> sigma(m1 + m2);
    learner->stage_strategies(0, sigma);
    for (int i = 0; i < 2; ++i) {
      const int rows = i == 0 ? m1 : m2, cols = i == 0 ? m2 : m1;
      NormalFormGame<double> zs({rows, cols});
      for (int r = 0; r < rows; ++r)
        for (int c = 0; c < cols; ++c) {
          const int joint = i == 0 ? r * m2 + c : c * m2 + r;
          zs.payoff(r * cols + c, 0) = i == 0 ? rew[joint].first : rew[joint].second;
          zs.payoff(r * cols + c, 1) = -zs.payoff(r * cols + c, 0);
        }
      const double v = values_of(*learner)[i];
      // The strategy guarantees v against every reply.
      for (int c = 0; c < cols; ++c) {
        double u = 0;
        for (int r = 0; r < rows; ++r) u += sigma[(i == 0 ? 0 : m1) + r] * zs.payoff(r * cols + c, 0);
        EXPECT_GE(u, v - 1e-9);
      }
      try {
        EXPECT_NEAR(solve_zero_sum(zs).value, v, 1e-7) << "trial " << trial << " player " << i;
        ++compared;
      } catch (const SolverError&) {
      }
    }
  }
  EXPECT_GT(compared, 100);
}

// CE-Q on chicken, one shot: (C,C) 6,6; (C,D) 2,7; (D,C) 7,2; (D,D) 0,0.
// Utilitarian: the welfare-maximising CE puts 1/2 on (C,C) and 1/4 on each of (C,D), (D,C):
// told C, a player's partner plays C with 2/3, so C pays 6(2/3) + 2(1/3) = 14/3 = 7(2/3) from
// D (indifferent, the binding constraint); total 6 + 9/4 + 9/4 = 10.5, 5.25 each. Putting
// more on (C,C) would break that constraint, and (D,D) only lowers welfare.
// Republican: max of the max payoff is 7 at a pure equilibrium (D,C) or (C,D).
// Libertarian: player 1's own best CE is (D,C), player 2's (C,D), each worth 7 to its owner;
// acting on their own distributions both play D: the crash (D,D), the known failure of l.
TEST(CeQ, ChickenUnderTheFourObjectives) {
  auto g = one_shot_game(2, 2, {{6, 6}, {2, 7}, {7, 2}, {0, 0}});
  auto run = [&](Algorithm a) {
    LearnerOptions o;
    o.algorithm = a;
    auto l = make_learner(g, o);
    explore(*l, g, 200, 3);
    return l;
  };
  auto u = run(Algorithm::kCeqUtilitarian);
  EXPECT_NEAR(values_of(*u)[0], 5.25, 1e-7);
  EXPECT_NEAR(values_of(*u)[1], 5.25, 1e-7);
  std::vector<double> joint(4);
  u->stage_joint_policy(0, joint);
  EXPECT_NEAR(joint[0], 0.5, 1e-7);
  EXPECT_NEAR(joint[1], 0.25, 1e-7);
  EXPECT_NEAR(joint[2], 0.25, 1e-7);
  EXPECT_NEAR(joint[3], 0, 1e-7);
  auto e = run(Algorithm::kCeqEgalitarian);  // symmetric here: the same 5.25 for both
  EXPECT_NEAR(std::min(values_of(*e)[0], values_of(*e)[1]), 5.25, 1e-7);
  auto r = run(Algorithm::kCeqRepublican);
  EXPECT_NEAR(std::max(values_of(*r)[0], values_of(*r)[1]), 7, 1e-7);
  auto l = run(Algorithm::kCeqLibertarian);
  EXPECT_NEAR(values_of(*l)[0], 7, 1e-7);
  EXPECT_NEAR(values_of(*l)[1], 7, 1e-7);
  Rng rng(5);
  EXPECT_EQ(l->exploit(0, rng), 3);  // (D, D)
  std::vector<double> marg(4);
  l->stage_strategies(0, marg);
  EXPECT_NEAR(marg[1], 1, 1e-7);  // player 1 plays D under its own CE
  EXPECT_NEAR(marg[3], 1, 1e-7);
}

// Properties on random repeated games: every stage policy is a probability distribution (the
// marginals and the joint), and Nash-Q's stage policy is an equilibrium of its own Q(s) with
// the values it backs up equal to the policy's expected Q.
TEST(Learners, RandomGamesGiveDistributionsAndVerifiedEquilibria) {
  Rng rng(2024);
  for (int trial = 0; trial < 40; ++trial) {
    const int m1 = 2 + static_cast<int>(rng.uniform_int(3)), m2 = 2 + static_cast<int>(rng.uniform_int(3));
    std::vector<std::pair<int, int>> rew;
    for (int j = 0; j < m1 * m2; ++j)
      rew.push_back({static_cast<int>(rng.uniform_int(11)) - 5, static_cast<int>(rng.uniform_int(11)) - 5});
    auto g = repeated_game(m1, m2, rew, Rational(1, 2));
    for (auto algo :
         {Algorithm::kNashQ, Algorithm::kIndependentQ, Algorithm::kFriendQ, Algorithm::kWolfPhc}) {
      LearnerOptions o;
      o.algorithm = algo;
      auto learner = make_learner(g, o);
      explore(*learner, g, 300, trial);
      std::vector<double> marg(m1 + m2), joint(m1 * m2);
      learner->stage_strategies(0, marg);
      learner->stage_joint_policy(0, joint);
      double s1 = 0, s2 = 0, sj = 0;
      for (int a = 0; a < m1; ++a) s1 += marg[a];
      for (int b = 0; b < m2; ++b) s2 += marg[m1 + b];
      for (double x : joint) sj += x;
      for (double x : marg) EXPECT_GE(x, 0);
      EXPECT_NEAR(s1, 1, 1e-12);
      EXPECT_NEAR(s2, 1, 1e-12);
      EXPECT_NEAR(sj, 1, 1e-12);
      if (algo != Algorithm::kNashQ) continue;
      NormalFormGame<double> stage({m1, m2});
      for (int j = 0; j < m1 * m2; ++j)
        for (int p = 0; p < 2; ++p) stage.payoff(j, p) = learner->q(0, j, p);
      StrategyProfile<double> sigma{{marg.begin(), marg.begin() + m1}, {marg.begin() + m1, marg.end()}};
      EXPECT_LE(max_regret(stage, sigma), 1e-9 * 10) << "trial " << trial;
      auto u = expected_payoffs(stage, sigma);
      auto* jl = dynamic_cast<JointActionLearner*>(learner.get());
      EXPECT_NEAR(jl->stage_values(0)[0], u[0], 1e-9);
      EXPECT_NEAR(jl->stage_values(0)[1], u[1], 1e-9);
    }
  }
}

// ---- Three and more robots ----------------------------------------------------------------

// A one-shot n-player game: every joint action (row-major, player 0 most significant) pays
// u(actions, player) and ends the episode, so one visit per entry with alpha = 1 gives Q = r.
StochasticGame one_shot_nplayer(const std::vector<int>& na,
                                const std::function<Rational(const std::vector<int>&, int)>& u) {
  const int n = static_cast<int>(na.size());
  StochasticGameBuilder b(n, {"a0", "a1", "a2", "a3"}, {"s", "t"}, Rational(9, 10));
  std::vector<int> s(n, 0), t(n, 1);
  std::vector<std::vector<std::uint8_t>> legal(n);
  int joints = 1;
  for (int p = 0; p < n; ++p) {
    for (int a = 0; a < na[p]; ++a) legal[p].push_back(static_cast<std::uint8_t>(a));
    joints *= na[p];
  }
  StateId ss = b.add_state(s, false, legal);
  StateId tt = b.add_state(t, true, {});
  b.set_start(ss);
  for (int j = 0; j < joints; ++j) {
    std::vector<int> act(n);
    for (int p = n - 1, rest = j; p >= 0; --p) {
      act[p] = rest % na[p];
      rest /= na[p];
    }
    std::vector<Rational> r;
    for (int p = 0; p < n; ++p) r.push_back(u(act, p));
    b.add_outcome(ss, j, tt, 1, r);
  }
  return b.build();
}

// Copies the one-shot table into the learner: one update per joint action with alpha = 1.
void fill_one_shot(Learner& l, const StochasticGame& g) {
  for (int j = 0; j < g.num_joint_actions(0); ++j)
    l.update(0, j, g.outcome_kind(g.transitions(0, j)[0].kind).reward, 1);
}

NormalFormGame<double> stage_of(const Learner& l, const StochasticGame& g) {
  std::vector<int> na;
  for (int p = 0; p < g.num_players(); ++p) na.push_back(g.num_actions(0, p));
  NormalFormGame<double> stage(na);
  for (int j = 0; j < g.num_joint_actions(0); ++j)
    for (int p = 0; p < g.num_players(); ++p) stage.payoff(j, p) = l.q(0, j, p);
  return stage;
}

// Each player i of three has two actions; its payoff depends on its own action a and the
// coalition's joint action (b, c) of the two others (in player order) through the same table
//   M[a][2b + c]:  a = 0: 2, -1, 4, 3;  a = 1: -1, 1, -2, 1.
// Mixing x on action 0 guarantees min(3x - 1, 1 - 2x, 6x - 2, 1 + 2x): the first two cross at
// x = 2/5 with 1/5, the others are larger there (2/5, 9/5), and moving x lowers one of the
// first two, so each player's Foe-Q value is 1/5 with the maximin strategy (2/5, 3/5).
Rational coalition_table(const std::vector<int>& act, int player) {
  static const int m[2][4] = {{2, -1, 4, 3}, {-1, 1, -2, 1}};
  int b = -1, c = -1;
  for (int p = 0; p < 3; ++p)
    if (p != player) (b < 0 ? b : c) = act[p];
  return m[act[player]][2 * b + c];
}

TEST(FoeQ, ThreeRobotsEachPlaysMaximinAgainstTheCoalition) {
  auto g = one_shot_nplayer({2, 2, 2}, coalition_table);
  LearnerOptions o;
  o.algorithm = Algorithm::kFoeQ;
  auto learner = make_learner(g, o);
  fill_one_shot(*learner, g);
  std::vector<double> sigma(6);
  learner->stage_strategies(0, sigma);
  for (int i = 0; i < 3; ++i) {
    EXPECT_NEAR(values_of(*learner)[i], 0.2, 1e-9) << i;
    EXPECT_NEAR(sigma[2 * i], 0.4, 1e-9) << i;
    auto lp = coalition_maximin(stage_of(*learner, g), i);
    EXPECT_NEAR(lp.value, 0.2, 1e-9) << i;
    EXPECT_NEAR(lp.strategy[0], 0.4, 1e-7) << i;
  }
}

// Two independent methods on random tables of 3 and 4 players: Foe-Q's values (Lemke-Howson
// on player i against the coalition) equal the LP's coalition maximin, and its strategy
// guarantees the value against every joint action of the others. For two players the LP
// equals solve_zero_sum's value.
TEST(FoeQ, CoalitionValuesAgreeWithTheLinearProgramOnRandomTables) {
  Rng rng(31);
  for (int trial = 0; trial < 40; ++trial) {
    const int n = 2 + static_cast<int>(rng.uniform_int(3));
    std::vector<int> na;
    for (int p = 0; p < n; ++p) na.push_back(2 + static_cast<int>(rng.uniform_int(n == 4 ? 1 : 2)));
    std::vector<int> table;
    int joints = 1;
    for (int a : na) joints *= a;
    for (int k = 0; k < joints * n; ++k) table.push_back(static_cast<int>(rng.uniform_int(21)) - 10);
    auto g = one_shot_nplayer(na, [&](const std::vector<int>& act, int p) {
      int j = 0;
      for (int q = 0; q < n; ++q) j = j * na[q] + act[q];
      return Rational(table[static_cast<std::size_t>(j * n + p)]);
    });
    LearnerOptions o;
    o.algorithm = Algorithm::kFoeQ;
    auto learner = make_learner(g, o);
    fill_one_shot(*learner, g);
    auto stage = stage_of(*learner, g);
    std::vector<double> sigma(std::accumulate(na.begin(), na.end(), std::size_t{0}));
    learner->stage_strategies(0, sigma);
    std::size_t first = 0;
    for (int i = 0; i < n; ++i) {
      const double v = values_of(*learner)[i];
      auto lp = coalition_maximin(stage, i);
      EXPECT_NEAR(lp.value, v, 1e-7) << "trial " << trial << " player " << i;
      if (n == 2 && i == 0) {
        EXPECT_NEAR(solve_zero_sum(stage).value, v, 1e-7) << "trial " << trial;
      }
      // Against each coalition action (profiles with player i on its action 0) the mix earns >= v.
      for (int j = 0; j < joints; ++j) {
        std::vector<int> act(n);
        for (int p = n - 1, rest = j; p >= 0; --p) {
          act[p] = rest % na[p];
          rest /= na[p];
        }
        if (act[i] != 0) continue;
        double earned = 0;
        for (int a = 0; a < na[i]; ++a) {
          act[i] = a;
          int k = 0;
          for (int q = 0; q < n; ++q) k = k * na[q] + act[q];
          earned += sigma[first + a] * stage.payoff(k, i);
        }
        EXPECT_GE(earned, v - 1e-9) << "trial " << trial << " player " << i;
      }
      first += static_cast<std::size_t>(na[i]);
    }
  }
}

// CE-Q with three robots: chicken between robots 1 and 2 ((C,C) 6,6; (C,D) 2,7; (D,C) 7,2;
// (D,D) 0,0, whatever robot 3 does), robot 3 has two actions and is always paid 10. Robot 3
// is indifferent, so the correlated equilibria are the distributions whose (1,2)-marginal is
// a CE of chicken (derivation in CeQ.ChickenUnderTheFourObjectives). Utilitarian: the
// marginal 1/2, 1/4, 1/4, 0 (5.25 each, 10 for robot 3). Egalitarian: robot 3's 10 is never
// the minimum, so the best CE for min(u1, u2) of chicken: 5.25 each by symmetry. Republican:
// robot 3's 10 beats anything chicken pays (at most 7): 10. Libertarian: each robot's own
// best CE is worth 7 to robots 1 and 2 and 10 to robot 3.
TEST(CeQ, ThreeRobotsChickenWithAnIndifferentThirdRobot) {
  const int chicken[2][2][2] = {{{6, 6}, {2, 7}}, {{7, 2}, {0, 0}}};
  auto g = one_shot_nplayer({2, 2, 2}, [&](const std::vector<int>& a, int p) {
    return Rational(p == 2 ? 10 : chicken[a[0]][a[1]][p]);
  });
  auto run = [&](Algorithm a) {
    LearnerOptions o;
    o.algorithm = a;
    auto l = make_learner(g, o);
    fill_one_shot(*l, g);
    return l;
  };
  auto u = run(Algorithm::kCeqUtilitarian);
  std::vector<double> joint(8);
  u->stage_joint_policy(0, joint);
  const double marginal[4] = {0.5, 0.25, 0.25, 0};
  for (int k = 0; k < 4; ++k) EXPECT_NEAR(joint[2 * k] + joint[2 * k + 1], marginal[k], 1e-7) << k;
  EXPECT_NEAR(values_of(*u)[0], 5.25, 1e-7);
  EXPECT_NEAR(values_of(*u)[1], 5.25, 1e-7);
  EXPECT_NEAR(values_of(*u)[2], 10, 1e-9);
  EXPECT_LE(correlated_regret(stage_of(*u, g), joint), 1e-7);
  auto e = run(Algorithm::kCeqEgalitarian);
  EXPECT_NEAR(std::min(values_of(*e)[0], values_of(*e)[1]), 5.25, 1e-7);
  auto r = run(Algorithm::kCeqRepublican);
  EXPECT_NEAR(values_of(*r)[2], 10, 1e-9);
  auto l = run(Algorithm::kCeqLibertarian);
  EXPECT_NEAR(values_of(*l)[0], 7, 1e-7);
  EXPECT_NEAR(values_of(*l)[1], 7, 1e-7);
  EXPECT_NEAR(values_of(*l)[2], 10, 1e-9);
}

// Every pure Nash equilibrium is a correlated equilibrium, so on random 3-player tables each
// CE-Q objective's optimum is at least its value at every pure equilibrium, and the
// distribution it plays has no profitable deviation.
TEST(CeQ, ThreeRobotsObjectivesDominateEveryPureEquilibrium) {
  Rng rng(12);
  int with_pure = 0;
  for (int trial = 0; trial < 30; ++trial) {
    std::vector<int> table;
    for (int k = 0; k < 27 * 3; ++k) table.push_back(static_cast<int>(rng.uniform_int(9)) - 4);
    auto g = one_shot_nplayer({3, 3, 3}, [&](const std::vector<int>& a, int p) {
      return Rational(table[static_cast<std::size_t>((a[0] * 9 + a[1] * 3 + a[2]) * 3 + p)]);
    });
    for (auto algo : {Algorithm::kCeqUtilitarian, Algorithm::kCeqEgalitarian, Algorithm::kCeqRepublican,
                      Algorithm::kCeqLibertarian}) {
      LearnerOptions o;
      o.algorithm = algo;
      auto l = make_learner(g, o);
      fill_one_shot(*l, g);
      auto stage = stage_of(*l, g);
      auto v = values_of(*l);
      auto objective = [&](const std::vector<double>& u) {
        switch (algo) {
          case Algorithm::kCeqUtilitarian:
            return u[0] + u[1] + u[2];
          case Algorithm::kCeqEgalitarian:
            return std::min({u[0], u[1], u[2]});
          case Algorithm::kCeqRepublican:
            return std::max({u[0], u[1], u[2]});
          default:
            return 0.0;
        }
      };
      std::vector<double> mine(v.begin(), v.end());
      if (algo != Algorithm::kCeqLibertarian) {
        std::vector<double> joint(27);
        l->stage_joint_policy(0, joint);
        EXPECT_LE(correlated_regret(stage, joint), 1e-7) << trial;
      }
      auto pure = pure_equilibria(stage);
      with_pure += algo == Algorithm::kCeqUtilitarian && !pure.empty() ? 1 : 0;
      for (const auto& eq : pure) {
        const auto& w = eq.payoffs;
        if (algo == Algorithm::kCeqLibertarian) {
          for (int p = 0; p < 3; ++p) EXPECT_GE(mine[p], w[p] - 1e-7) << trial << " player " << p;
        } else {
          EXPECT_GE(objective(mine), objective(w) - 1e-7) << trial << " " << algorithm_name(algo);
        }
      }
    }
  }
  EXPECT_GT(with_pure, 10);
}

// Nash-Q, Friend-Q, independent Q and WoLF-PHC with three robots. A prisoner's dilemma of
// three: each robot is paid 2 for every other robot that cooperates (action 0) and 1 for
// defecting itself, so defecting dominates and the one equilibrium is (D, D, D), worth 1 to
// each; Friend-Q's best joint action for each robot is the others cooperating while it
// defects (5); under uniform exploration of the others an own-action learner sees
// Q(C) = 2, Q(D) = 3 (one shot).
TEST(Learners, ThreeRobotsPrisonersDilemma) {
  auto g = one_shot_nplayer({2, 2, 2}, [](const std::vector<int>& a, int p) {
    int others = 0;
    for (int q = 0; q < 3; ++q) others += q != p && a[q] == 0 ? 1 : 0;
    return Rational(2 * others + (a[p] == 1 ? 1 : 0));
  });
  LearnerOptions o;
  auto nash = make_learner(g, o);
  fill_one_shot(*nash, g);
  std::vector<double> sigma(6);
  nash->stage_strategies(0, sigma);
  EXPECT_EQ(sigma, (std::vector<double>{0, 1, 0, 1, 0, 1}));
  for (int p = 0; p < 3; ++p) EXPECT_EQ(values_of(*nash)[p], 1);
  Rng rng(3);
  EXPECT_EQ(nash->exploit(0, rng), 7);

  o.algorithm = Algorithm::kFriendQ;
  auto friends = make_learner(g, o);
  fill_one_shot(*friends, g);
  for (int p = 0; p < 3; ++p) EXPECT_EQ(values_of(*friends)[p], 5);

  for (auto algo : {Algorithm::kIndependentQ, Algorithm::kWolfPhc}) {
    o.algorithm = algo;
    auto l = make_learner(g, o);
    explore(*l, g, 60000, 9);
    for (int p = 0; p < 3; ++p) {
      // q(s, joint, p) reads player p's own-action value; joint 0 is all C, joint 7 all D.
      EXPECT_NEAR(l->q(0, 0, p), 2, 0.1) << algorithm_name(algo);
      EXPECT_NEAR(l->q(0, 7, p), 3, 0.1) << algorithm_name(algo);
    }
    l->stage_strategies(0, sigma);
    for (int p = 0; p < 3; ++p) EXPECT_NEAR(sigma[2 * p] + sigma[2 * p + 1], 1, 1e-12);
    if (algo == Algorithm::kIndependentQ) {
      EXPECT_EQ(l->exploit(0, rng), 7);
    }
  }
}

}  // namespace
}  // namespace nashgrid
