// Small stochastic games whose equilibria can be derived by hand, for the analysis tests and
// examples. Each function's comment gives the game; the tests give the algebra.
#pragma once

#include <string>
#include <vector>

#include "nashgrid/core/random.h"
#include "nashgrid/core/rational.h"
#include "nashgrid/game/stochastic_game.h"

namespace nashgrid::test_games {

// Two robots, each on its own corridor of cells 0..k_i (labels "a0".."ak1", "b0".."bk2"),
// starting at 0; actions Fwd and Back (Back only away from cell 0). Reaching one's last cell
// pays 100 and ends the game (both can arrive together). Start: (a0, b0).
inline StochasticGame corridor_game(int k1, int k2, const Rational& beta) {
  std::vector<std::string> labels;
  for (int x = 0; x <= k1; ++x) labels.push_back("a" + std::to_string(x));
  for (int x = 0; x <= k2; ++x) labels.push_back("b" + std::to_string(x));
  StochasticGameBuilder b(2, {"Fwd", "Back"}, labels, beta);
  auto id = [&](int x1, int x2) { return static_cast<StateId>(x1 * (k2 + 1) + x2); };
  for (int x1 = 0; x1 <= k1; ++x1)
    for (int x2 = 0; x2 <= k2; ++x2) {
      int pos[2] = {x1, k1 + 1 + x2};
      bool term = x1 == k1 || x2 == k2;
      std::vector<std::uint8_t> a1{0}, a2{0};
      if (x1 > 0) a1.push_back(1);
      if (x2 > 0) a2.push_back(1);
      b.add_state(pos, term, {a1, a2});
    }
  b.set_start(id(0, 0));
  for (int x1 = 0; x1 <= k1; ++x1)
    for (int x2 = 0; x2 <= k2; ++x2) {
      if (x1 == k1 || x2 == k2) continue;
      int n1 = x1 > 0 ? 2 : 1, n2 = x2 > 0 ? 2 : 1;
      for (int i = 0; i < n1; ++i)
        for (int j = 0; j < n2; ++j) {
          int y1 = i == 0 ? x1 + 1 : x1 - 1, y2 = j == 0 ? x2 + 1 : x2 - 1;
          b.add_outcome(id(x1, x2), i * n2 + j, id(y1, y2), 1,
                        {Rational(y1 == k1 ? 100 : 0), Rational(y2 == k2 ? 100 : 0)});
        }
    }
  return b.build();
}

// One decision state "s" (labels "s", "t"): each robot picks Left or Right. Different
// choices end the game paying `success` to both; equal ones collide: `collision` to both and
// the state repeats. (Like the paper's lower floor in Scenario I.)
inline StochasticGame anti_coordination_game(const Rational& beta, const Rational& success,
                                             const Rational& collision) {
  StochasticGameBuilder b(2, {"Left", "Right"}, {"s", "t"}, beta);
  int s[2] = {0, 0}, t[2] = {1, 1};
  StateId ss = b.add_state(s, false, {{0, 1}, {0, 1}});
  StateId tt = b.add_state(t, true, {});
  b.set_start(ss);
  for (int j = 0; j < 4; ++j) {
    bool same = j == 0 || j == 3;
    if (same)
      b.add_outcome(ss, j, ss, 1, {collision, collision});
    else
      b.add_outcome(ss, j, tt, 1, {success, success});
  }
  return b.build();
}

// One decision state: (Left, Left) pays nothing and repeats; (Left, Right) and (Right, Left)
// end the game paying 1 to both; (Right, Right) ends it paying 0. Its symmetric mixed
// stationary equilibrium has an irrational value when sqrt(1 - beta) is irrational.
inline StochasticGame quadratic_game(const Rational& beta) {
  StochasticGameBuilder b(2, {"Left", "Right"}, {"s", "t"}, beta);
  int s[2] = {0, 0}, t[2] = {1, 1};
  StateId ss = b.add_state(s, false, {{0, 1}, {0, 1}});
  StateId tt = b.add_state(t, true, {});
  b.set_start(ss);
  b.add_outcome(ss, 0, ss, 1, {0, 0});
  b.add_outcome(ss, 1, tt, 1, {1, 1});
  b.add_outcome(ss, 2, tt, 1, {1, 1});
  b.add_outcome(ss, 3, tt, 1, {0, 0});
  return b.build();
}

// The paper's Table 2 contest in one state "s" (labels "s", "t"): each robot plays Go or
// Wait. (Go, Wait) and (Wait, Go): the one going arrives (100 to it, 50 to the other) and the
// game ends. (Go, Go): each arrives with probability p (same payoffs), else (1 - 2p) both stay
// with reward 0. (Wait, Wait): both stay, reward -1 each.
inline StochasticGame contest_game(const Rational& p, const Rational& beta) {
  StochasticGameBuilder b(2, {"Go", "Wait"}, {"s", "t"}, beta);
  int s[2] = {0, 0}, t[2] = {1, 1};
  StateId ss = b.add_state(s, false, {{0, 1}, {0, 1}});
  StateId tt = b.add_state(t, true, {});
  b.set_start(ss);
  if (sgn(p) > 0) b.add_outcome(ss, 0, tt, p, {100, 50});
  if (sgn(p) > 0) b.add_outcome(ss, 0, tt, p, {50, 100});
  if (1 - 2 * p > 0) b.add_outcome(ss, 0, ss, 1 - 2 * p, {0, 0});
  b.add_outcome(ss, 1, tt, 1, {100, 50});
  b.add_outcome(ss, 2, tt, 1, {50, 100});
  b.add_outcome(ss, 3, ss, 1, {-1, -1});
  return b.build();
}

// A random small game for property tests: two players, states 0..k-1 (k in 2..5) play on,
// state k is terminal. Each joint action has one or two outcomes with
// probabilities in quarters, random next states and integer rewards in [-2, 5].
inline StochasticGame random_game(Rng& rng) {
  const int k = 2 + static_cast<int>(rng.uniform_int(4));
  std::vector<std::string> labels;
  for (int c = 0; c <= k; ++c) labels.push_back("c" + std::to_string(c));
  StochasticGameBuilder b(2, {"a", "b", "c"}, labels, Rational(9, 10));
  std::vector<int> na1, na2;
  for (int s = 0; s <= k; ++s) {
    int pos[2] = {s, s};
    int n1 = 2 + static_cast<int>(rng.uniform_int(2)), n2 = 2 + static_cast<int>(rng.uniform_int(2));
    std::vector<std::uint8_t> a1, a2;
    for (int a = 0; a < n1; ++a) a1.push_back(static_cast<std::uint8_t>(a));
    for (int a = 0; a < n2; ++a) a2.push_back(static_cast<std::uint8_t>(a));
    b.add_state(pos, s == k, {a1, a2});
    na1.push_back(n1);
    na2.push_back(n2);
  }
  b.set_start(0);
  auto reward = [&] { return Rational(static_cast<long>(rng.uniform_int(8)) - 2); };
  for (int s = 0; s < k; ++s)
    for (int j = 0; j < na1[s] * na2[s]; ++j) {
      int split = 1 + static_cast<int>(rng.uniform_int(3));  // quarters to the first outcome
      if (rng.uniform_int(2) == 0) split = 4;
      b.add_outcome(s, j, static_cast<StateId>(rng.uniform_int(k + 1)), Rational(split, 4),
                    {reward(), reward()});
      if (split < 4)
        b.add_outcome(s, j, static_cast<StateId>(rng.uniform_int(k + 1)), Rational(4 - split, 4),
                      {reward(), reward()});
    }
  return b.build();
}

}  // namespace nashgrid::test_games
