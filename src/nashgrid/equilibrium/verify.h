// Verification of a strategy profile: expected payoffs, each player's regret (the gain of its
// best pure deviation), and the Nash test. Exact for Rational, so that every equilibrium the
// library returns can be checked independently of how it was found.
#pragma once

#include <algorithm>
#include <cmath>
#include <vector>

#include "nashgrid/core/error.h"
#include "nashgrid/core/rational.h"
#include "nashgrid/equilibrium/bimatrix.h"
#include "nashgrid/equilibrium/normal_form.h"

namespace nashgrid {

template <class T>
using StrategyProfile = std::vector<std::vector<T>>;

namespace detail {
template <class T>
void check_profile_shape(const NormalFormGame<T>& game, const StrategyProfile<T>& s) {
  if (static_cast<int>(s.size()) != game.num_players())
    throw Error("strategy profile: wrong number of players");
  for (int p = 0; p < game.num_players(); ++p)
    if (static_cast<int>(s[p].size()) != game.num_actions(p))
      throw Error("strategy profile: wrong number of actions for player " + std::to_string(p));
}
}  // namespace detail

// deviation[p][a] = player p's expected payoff when it plays action a and the others play s.
template <class T>
StrategyProfile<T> deviation_payoffs(const NormalFormGame<T>& game, const StrategyProfile<T>& s) {
  detail::check_profile_shape(game, s);
  const int n = game.num_players();
  StrategyProfile<T> dev(n);
  for (int p = 0; p < n; ++p) dev[p].assign(game.num_actions(p), T(0));
  std::vector<int> a(n, 0);
  T others;
  for (std::size_t k = 0; k < game.num_profiles(); ++k) {
    for (int p = 0; p < n; ++p) {
      others = 1;
      for (int q = 0; q < n && others != 0; ++q)
        if (q != p) others *= s[q][a[q]];
      if (others != 0) dev[p][a[p]] += others * game.payoff(k, p);
    }
    game.next_profile(a);
  }
  return dev;
}

template <class T>
std::vector<T> expected_payoffs(const NormalFormGame<T>& game, const StrategyProfile<T>& s) {
  const auto dev = deviation_payoffs(game, s);
  std::vector<T> u(game.num_players(), T(0));
  for (int p = 0; p < game.num_players(); ++p)
    for (int a = 0; a < game.num_actions(p); ++a) u[p] += s[p][a] * dev[p][a];
  return u;
}

// regret[p] = max_a u_p(a, s_-p) - u_p(s) >= 0 (up to rounding in doubles).
template <class T>
std::vector<T> regrets(const NormalFormGame<T>& game, const StrategyProfile<T>& s) {
  const auto dev = deviation_payoffs(game, s);
  std::vector<T> r(game.num_players());
  for (int p = 0; p < game.num_players(); ++p) {
    T u = 0;
    for (int a = 0; a < game.num_actions(p); ++a) u += s[p][a] * dev[p][a];
    r[p] = *std::max_element(dev[p].begin(), dev[p].end()) - u;
  }
  return r;
}

template <class T>
T max_regret(const NormalFormGame<T>& game, const StrategyProfile<T>& s) {
  const auto r = regrets(game, s);
  return *std::max_element(r.begin(), r.end());
}

// The bimatrix forms of the same.
template <class T>
std::vector<T> expected_payoffs(const Bimatrix<T>& g, const StrategyProfile<T>& s) {
  return expected_payoffs(to_normal_form(g), s);
}
template <class T>
std::vector<T> regrets(const Bimatrix<T>& g, const StrategyProfile<T>& s) {
  return regrets(to_normal_form(g), s);
}

// True when every strategy is a probability vector (entries >= -tol, sum within tol of 1)
// and no player can gain more than tol by deviating. tol is absolute, in payoff units.
bool is_nash(const NormalFormGame<double>& game, const StrategyProfile<double>& s, double tol);
bool is_nash(const Bimatrix<double>& game, const StrategyProfile<double>& s, double tol);
// Exact: probability vectors and zero regret.
bool is_nash(const NormalFormGame<Rational>& game, const StrategyProfile<Rational>& s);

// True when every player plays one action with probability 1.
template <class T>
bool is_pure(const Equilibrium<T>& e) {
  for (const auto& st : e.strategies)
    for (const auto& x : st)
      if (x != T(0) && x != T(1)) return false;
  return true;
}

// Each exact number rounded once to the nearest double (correct to the last digit, unlike
// a solve in doubles).
std::vector<Equilibrium<double>> nearest_doubles(const std::vector<Equilibrium<Rational>>& eqs);

}  // namespace nashgrid
