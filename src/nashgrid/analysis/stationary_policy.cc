#include "nashgrid/analysis/stationary_policy.h"

#include <cmath>

namespace nashgrid {

template <class T>
PolicyTable<T>::PolicyTable(const StochasticGame& game, Zero) : n_(game.num_players()) {
  const StateId S = game.num_states();
  first_.reserve(static_cast<std::size_t>(S) * n_ + 1);
  first_.push_back(0);
  for (StateId s = 0; s < S; ++s)
    for (int p = 0; p < n_; ++p) first_.push_back(first_.back() + game.num_actions(s, p));
  probs_.resize(first_.back());
}

template <class T>
PolicyTable<T>::PolicyTable(const StochasticGame& game) : PolicyTable(game, Zero{}) {
  const StateId S = game.num_states();
  std::vector<T> uniform;  // [k]: 1 / k, formed once per number of actions
  for (StateId s = 0; s < S; ++s)
    for (int p = 0; p < n_; ++p) {
      auto st = strategy(s, p);
      if (st.size() >= uniform.size())
        for (std::size_t k = uniform.size(); k <= st.size(); ++k)
          uniform.push_back(k == 0 ? T(0) : T(T(1) / T(static_cast<int>(k))));
      for (auto& x : st) x = uniform[st.size()];
    }
}

template <class T>
T PolicyTable<T>::joint_probability(const StochasticGame& game, StateId s, int joint) const {
  int unused = 0;
  return others_probability(game, s, joint, -1, unused);  // player -1: nobody is left out
}

template <class T>
T PolicyTable<T>::others_probability(const StochasticGame& game, StateId s, int joint, int player,
                                     int& own) const {
  return detail::others_probability<T>(*this, game, s, joint, player, own);
}

template class PolicyTable<double>;

ExactPolicy::ExactPolicy(const StochasticGame& game, Zero) : n_(game.num_players()) {
  const StateId S = game.num_states();
  first_.reserve(static_cast<std::size_t>(S) * n_ + 1);
  first_.push_back(0);
  for (StateId s = 0; s < S; ++s)
    for (int p = 0; p < n_; ++p) first_.push_back(first_.back() + game.num_actions(s, p));
  index_.assign(first_.back(), 0);  // id 0: the table's 0
}

ExactPolicy::ExactPolicy(const StochasticGame& game) : ExactPolicy(game, Zero{}) {
  std::vector<Id> uniform;  // [k]: the id of 1 / k
  for (std::size_t k = 0; k + 1 < first_.size(); ++k) {
    const std::size_t m = first_[k + 1] - first_[k];
    while (uniform.size() <= m)
      uniform.push_back(uniform.empty() ? 0 : table_.intern(Rational(1, static_cast<long>(uniform.size()))));
    for (std::size_t i = first_[k]; i < first_[k + 1]; ++i) index_[i] = uniform[m];
  }
}

Rational ExactPolicy::joint_probability(const StochasticGame& game, StateId s, int joint) const {
  int unused = 0;
  return others_probability(game, s, joint, -1, unused);  // player -1: nobody is left out
}

Rational ExactPolicy::others_probability(const StochasticGame& game, StateId s, int joint, int player,
                                         int& own) const {
  return detail::others_probability<Rational>(*this, game, s, joint, player, own);
}

std::size_t ExactPolicy::memory_bytes() const {
  return first_.capacity() * sizeof(std::size_t) + index_.capacity() * sizeof(Id) + table_.memory_bytes();
}

Rational simplest_rational_between(const Rational& lo_in, const Rational& hi_in) {
  // Classic recursion on continued fractions: if an integer lies in [lo, hi] take the one
  // nearest zero; otherwise peel off the common integer part and recurse on the reciprocals.
  Rational lo = lo_in, hi = hi_in;
  if (lo > hi) std::swap(lo, hi);
  if (lo <= 0 && hi >= 0) return Rational(0);
  bool neg = hi < 0;
  if (neg) {
    Rational t = -lo;
    lo = -hi;
    hi = t;
  }
  // Now 0 < lo <= hi. Iterative form with convergents p/q.
  mpz_class p0 = 0, q0 = 1, p1 = 1, q1 = 0;  // h_{-2}, h_{-1}
  for (int guard = 0; guard < 10000; ++guard) {
    mpz_class a;
    mpz_fdiv_q(a.get_mpz_t(), lo.get_num_mpz_t(), lo.get_den_mpz_t());  // floor(lo)
    Rational fa(a);
    if (fa == lo || Rational(a + 1) <= hi) {
      // an integer lies in [lo, hi]: ceil(lo)
      mpz_class c = fa == lo ? a : mpz_class(a + 1);
      Rational r(c * p1 + p0, c * q1 + q0);
      r.canonicalize();
      return neg ? Rational(-r) : r;
    }
    mpz_class p2 = a * p1 + p0, q2 = a * q1 + q0;
    p0 = p1;
    q0 = q1;
    p1 = p2;
    q1 = q2;
    Rational nlo = 1 / (hi - fa), nhi = 1 / (lo - fa);
    lo = nlo;
    hi = nhi;
  }
  return lo_in;
}

Rational simplest_rational_within(double x, double tol) {
  Rational c = rational_from_double(x), t = rational_from_double(std::abs(tol));
  return simplest_rational_between(c - t, c + t);
}

ExactPolicy rationalize(const StochasticGame& game, const StationaryPolicy& policy, double tolerance) {
  ExactPolicy out(game, ExactPolicy::Zero{});
  std::vector<Rational> ex;
  for (StateId s = 0; s < game.num_states(); ++s)
    for (int p = 0; p < game.num_players(); ++p) {
      auto in = policy.strategy(s, p);
      if (in.empty()) continue;
      ex.resize(in.size());
      std::size_t big = 0;
      bool pure = true;  // one entry 1, the others below the tolerance (0): the common case
      for (std::size_t a = 0; a < in.size(); ++a) {
        if (in[a] > in[big]) big = a;
        pure = pure && (in[a] < tolerance || (in[a] == 1 && a == big));
      }
      if (pure && in[big] == 1) {  // entries are 0 already
        out.set(s, p, static_cast<int>(big), Rational(1));
        continue;
      }
      for (std::size_t a = 0; a < in.size(); ++a) {
        if (in[a] < tolerance)
          ex[a] = 0;
        else if (in[a] == 1)
          ex[a] = 1;  // the simplest rational near 1 is 1
        else
          ex[a] = simplest_rational_within(in[a], tolerance);
      }
      bool others_zero = true;
      for (std::size_t a = 0; a < in.size(); ++a) others_zero = others_zero && (a == big || sgn(ex[a]) == 0);
      if (others_zero) {
        ex[big] = 1;
      } else {
        Rational rest = 1;
        for (std::size_t a = 0; a < in.size(); ++a)
          if (a != big) rest -= ex[a];
        ex[big] = rest;
      }
      for (std::size_t a = 0; a < in.size(); ++a) out.set(s, p, static_cast<int>(a), ex[a]);
    }
  return out;
}

StationaryPolicy to_double(const StochasticGame& game, const ExactPolicy& policy) {
  StationaryPolicy out(game);
  for (StateId s = 0; s < game.num_states(); ++s) {
    auto in = policy.state_strategies(s);
    auto o = out.state_strategies(s);
    for (std::size_t k = 0; k < in.size(); ++k) o[k] = in[k].get_d();
  }
  return out;
}

}  // namespace nashgrid
