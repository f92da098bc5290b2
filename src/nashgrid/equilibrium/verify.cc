#include "nashgrid/equilibrium/verify.h"

#include "nashgrid/core/rational.h"

namespace nashgrid {

namespace {
template <class T>
bool shape_ok(const NormalFormGame<T>& game, const StrategyProfile<T>& s) {
  if (static_cast<int>(s.size()) != game.num_players()) return false;
  for (int p = 0; p < game.num_players(); ++p)
    if (static_cast<int>(s[p].size()) != game.num_actions(p)) return false;
  return true;
}
}  // namespace

bool is_nash(const NormalFormGame<double>& game, const StrategyProfile<double>& s, double tol) {
  if (!shape_ok(game, s)) return false;
  for (const auto& sp : s) {
    double sum = 0;
    for (double v : sp) {
      if (!std::isfinite(v) || v < -tol) return false;
      sum += v;
    }
    if (std::abs(sum - 1.0) > tol) return false;
  }
  for (double r : regrets(game, s))
    if (!(r <= tol)) return false;
  return true;
}

bool is_nash(const Bimatrix<double>& game, const StrategyProfile<double>& s, double tol) {
  return is_nash(to_normal_form(game), s, tol);
}

bool is_nash(const NormalFormGame<Rational>& game, const StrategyProfile<Rational>& s) {
  if (!shape_ok(game, s)) return false;
  for (const auto& sp : s) {
    Rational sum = 0;
    for (const auto& v : sp) {
      if (v < 0) return false;
      sum += v;
    }
    if (sum != 1) return false;
  }
  for (const auto& r : regrets(game, s))
    if (r != 0) return false;
  return true;
}

std::vector<Equilibrium<double>> nearest_doubles(const std::vector<Equilibrium<Rational>>& eqs) {
  std::vector<Equilibrium<double>> out;
  out.reserve(eqs.size());
  for (const auto& e : eqs) {
    Equilibrium<double>& d = out.emplace_back();
    for (const auto& s : e.strategies) {
      auto& row = d.strategies.emplace_back();
      for (const auto& v : s) row.push_back(nearest_double(v));
    }
    for (const auto& v : e.payoffs) d.payoffs.push_back(nearest_double(v));
  }
  return out;
}

}  // namespace nashgrid
