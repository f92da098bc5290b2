#include "nashgrid/equilibrium/pure.h"

#include "nashgrid/core/rational.h"
#include "nashgrid/equilibrium/nplayer_pure.h"

namespace nashgrid {

template <class T>
std::vector<std::size_t> pure_equilibrium_profiles(const NormalFormGame<T>& game) {
  const int n = game.num_players();
  std::vector<std::size_t> stride(n, 1);  // index step of one action of player p
  for (int p = n - 1; p > 0; --p) stride[p - 1] = stride[p] * static_cast<std::size_t>(game.num_actions(p));
  std::vector<std::size_t> out;
  std::vector<int> a(n, 0);
  for (std::size_t k = 0; k < game.num_profiles(); ++k) {
    bool stable = true;
    for (int p = 0; p < n && stable; ++p) {
      const T& u = game.payoff(k, p);
      const std::size_t base = k - static_cast<std::size_t>(a[p]) * stride[p];
      for (int b = 0; b < game.num_actions(p); ++b)
        if (b != a[p] && game.payoff(base + static_cast<std::size_t>(b) * stride[p], p) > u) {
          stable = false;
          break;
        }
    }
    if (stable) out.push_back(k);
    game.next_profile(a);
  }
  return out;
}

template <class T>
Equilibrium<T> pure_profile_as_equilibrium(const NormalFormGame<T>& game, std::size_t profile) {
  Equilibrium<T> e;
  const auto a = game.profile(profile);
  for (int p = 0; p < game.num_players(); ++p) {
    e.strategies.emplace_back(game.num_actions(p), T(0));
    e.strategies[p][a[p]] = 1;
    e.payoffs.push_back(game.payoff(profile, p));
  }
  return e;
}

template <class T>
std::vector<Equilibrium<T>> pure_equilibria(const NormalFormGame<T>& game) {
  std::vector<Equilibrium<T>> out;
  // One pass per player (linear in the profiles); the direct check above is quadratic on
  // m x 2 games (100000 x 2: over a minute and 3 GB).
  PureEquilibriumMarks marks;
  for (std::size_t k : marks.find(game)) out.push_back(pure_profile_as_equilibrium(game, k));
  return out;
}

template std::vector<std::size_t> pure_equilibrium_profiles(const NormalFormGame<double>&);
template std::vector<std::size_t> pure_equilibrium_profiles(const NormalFormGame<Rational>&);
template std::vector<Equilibrium<double>> pure_equilibria(const NormalFormGame<double>&);
template Equilibrium<double> pure_profile_as_equilibrium(const NormalFormGame<double>&, std::size_t);
template Equilibrium<Rational> pure_profile_as_equilibrium(const NormalFormGame<Rational>&, std::size_t);
template std::vector<Equilibrium<Rational>> pure_equilibria(const NormalFormGame<Rational>&);

}  // namespace nashgrid
