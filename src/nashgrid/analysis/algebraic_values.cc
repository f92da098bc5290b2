#include "nashgrid/analysis/algebraic_values.h"

#include <cmath>
#include <cstdio>

#include "nashgrid/analysis/equilibrium_search.h"
#include "nashgrid/analysis/policy_evaluation.h"

namespace nashgrid {

namespace {

Rational determinant(std::vector<Rational> a, int m) {
  Rational det = 1;
  for (int c = 0; c < m; ++c) {
    int piv = -1;
    for (int r = c; r < m; ++r)
      if (sgn(a[static_cast<std::size_t>(r) * m + c]) != 0) {
        piv = r;
        break;
      }
    if (piv < 0) return 0;
    if (piv != c) {
      for (int k = 0; k < m; ++k)
        std::swap(a[static_cast<std::size_t>(piv) * m + k], a[static_cast<std::size_t>(c) * m + k]);
      det = -det;
    }
    const Rational p = a[static_cast<std::size_t>(c) * m + c];
    det *= p;
    for (int r = c + 1; r < m; ++r) {
      Rational f = a[static_cast<std::size_t>(r) * m + c] / p;
      if (sgn(f) == 0) continue;
      for (int k = c; k < m; ++k)
        a[static_cast<std::size_t>(r) * m + k] -= f * a[static_cast<std::size_t>(c) * m + k];
    }
  }
  return det;
}

// Coefficients (constant first) of the polynomial through (x_k, y_k), x_k = 0, 1, ..., by
// Newton's divided differences expanded into the monomial basis.
std::vector<Rational> interpolate(const std::vector<Rational>& y) {
  const int n = static_cast<int>(y.size());
  std::vector<Rational> dd = y;
  for (int j = 1; j < n; ++j)
    for (int i = n - 1; i >= j; --i) dd[i] = (dd[i] - dd[i - 1]) / j;  // x_i - x_{i-j} = j
  std::vector<Rational> coef(n, Rational(0)), basis{Rational(1)};
  for (int i = 0; i < n; ++i) {
    for (std::size_t k = 0; k < basis.size(); ++k) coef[k] += dd[i] * basis[k];
    // basis *= (x - i)
    std::vector<Rational> next(basis.size() + 1, Rational(0));
    for (std::size_t k = 0; k < basis.size(); ++k) {
      next[k + 1] += basis[k];
      next[k] -= basis[k] * i;
    }
    basis = std::move(next);
  }
  while (coef.size() > 1 && sgn(coef.back()) == 0) coef.pop_back();
  // Integer coefficients without common factor, leading coefficient positive.
  mpz_class l = 1, g = 0;
  for (auto& c : coef) mpz_lcm(l.get_mpz_t(), l.get_mpz_t(), c.get_den_mpz_t());
  for (auto& c : coef) {
    c *= l;
    mpz_gcd(g.get_mpz_t(), g.get_mpz_t(), c.get_num_mpz_t());
  }
  if (g != 0)
    for (auto& c : coef) c /= g;
  if (sgn(coef.back()) < 0)
    for (auto& c : coef) c = -c;
  return coef;
}

Rational eval(const std::vector<Rational>& p, const Rational& x) {
  Rational v = 0;
  for (std::size_t k = p.size(); k-- > 0;) v = v * x + p[k];
  return v;
}

// n = k^2 f with f square-free as far as trial division up to 10^5 finds.
void square_part(const mpz_class& n, mpz_class& k, mpz_class& f) {
  k = 1;
  f = n;
  for (unsigned long p = 2; p < 100000 && p * p <= f; ++p) {
    mpz_class pp = p * p;
    while (mpz_divisible_p(f.get_mpz_t(), pp.get_mpz_t())) {
      f /= pp;
      k *= p;
    }
  }
}

std::string poly_text(const std::vector<Rational>& p) {
  std::string out;
  for (std::size_t k = p.size(); k-- > 0;) {
    if (sgn(p[k]) == 0) continue;
    mpz_class c = p[k].get_num();
    std::string mag = abs(c) == 1 && k > 0 ? "" : mpz_class(abs(c)).get_str();
    std::string var = k == 0 ? "" : k == 1 ? "v" : "v^" + std::to_string(k);
    out += out.empty() ? (c < 0 ? "-" : "") : (c < 0 ? " - " : " + ");
    out += mag + (mag.empty() || var.empty() ? "" : " ") + var;
  }
  return out.empty() ? "0" : out;
}

}  // namespace

namespace {
std::string decimal(double x) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.15g", x);
  return buf;
}
}  // namespace

std::string AlgebraicValue::describe() const {
  std::string who = "value of player " + std::to_string(player + 1);
  std::string poly = poly_text(polynomial) + " = 0";
  if (rational) return who + " is rational: " + to_string(exact) + " (root of " + poly + ")";
  if (proven_irrational)
    return who + " is irrational: " + closed_form + " = " + decimal(approx) + ", a root of " + poly +
           " (its discriminant is not a square)";
  return who + " = " + decimal(approx) + " is a root of " + poly + "; whether it is rational was not decided";
}

std::vector<AlgebraicValue> algebraic_values(const StochasticGame& game, const Certificate& c) {
  std::vector<AlgebraicValue> out;
  if (game.num_players() != 2) return out;
  StateId mixed = -1;
  for (StateId s = 0; s < game.num_states(); ++s) {
    if (game.is_terminal(s)) continue;
    for (int p = 0; p < 2; ++p) {
      int support = 0;
      for (const auto& x : c.policy.strategy(s, p)) support += sgn(x) > 0 ? 1 : 0;
      if (support > 1) {
        if (mixed >= 0 && mixed != s) return out;  // two mixed states: not handled
        mixed = s;
      }
    }
  }
  if (mixed < 0) return out;
  const StateId s = mixed;
  // Play must not come back to s except by staying: then every other value is fixed.
  for (int j = 0; j < game.num_joint_actions(s); ++j) {
    if (sgn(c.policy.joint_probability(game, s, j)) == 0) continue;
    for (const Transition& t : game.transitions(s, j)) {
      if (t.next == s) continue;
      for (StateId r : reachable_states(game, c.policy, t.next))
        if (r == s) return out;
    }
  }
  const int R = game.num_actions(s, 0), C = game.num_actions(s, 1);
  const Rational& beta = game.discount_exact();
  std::vector<int> sup[2];
  for (int p = 0; p < 2; ++p) {
    auto st = c.policy.strategy(s, p);
    for (int a = 0; a < static_cast<int>(st.size()); ++a)
      if (sgn(st[a]) > 0) sup[p].push_back(a);
  }
  if (sup[0].size() != sup[1].size()) return out;
  const int m = static_cast<int>(sup[0].size());
  // Per joint action: constant part of Q for each player, and the chance of staying in s.
  std::vector<Rational> cst(static_cast<std::size_t>(R) * C * 2), stay(static_cast<std::size_t>(R) * C);
  for (int j = 0; j < R * C; ++j)
    for (const Transition& t : game.transitions(s, j)) {
      const OutcomeKind& k = game.outcome_kind(t.kind);
      for (int p = 0; p < 2; ++p) {
        cst[static_cast<std::size_t>(j) * 2 + p] += k.prob_exact * k.reward_exact[p];
        if (t.next != s)
          cst[static_cast<std::size_t>(j) * 2 + p] +=
              k.prob_exact * beta * c.values[static_cast<std::size_t>(t.next) * 2 + p];
      }
      if (t.next == s) stay[j] += k.prob_exact;
    }
  for (int p = 0; p < 2; ++p) {
    std::vector<Rational> samples;
    for (int x = 0; x <= m + 1; ++x) {
      const int u = m + 1;
      std::vector<Rational> a(static_cast<std::size_t>(u) * u);
      for (int r = 0; r < m; ++r) {
        for (int col = 0; col < m; ++col) {
          int i = p == 0 ? sup[0][r] : sup[0][col], j = p == 0 ? sup[1][col] : sup[1][r];
          int joint = i * C + j;
          a[static_cast<std::size_t>(r) * u + col] =
              cst[static_cast<std::size_t>(joint) * 2 + p] + beta * stay[joint] * x;
        }
        a[static_cast<std::size_t>(r) * u + m] = -x;
      }
      for (int col = 0; col < m; ++col) a[static_cast<std::size_t>(m) * u + col] = 1;
      a[static_cast<std::size_t>(m) * u + m] = -1;
      samples.push_back(determinant(std::move(a), u));
    }
    AlgebraicValue av;
    av.state = s;
    av.player = p;
    av.polynomial = interpolate(samples);
    av.approx = c.values[static_cast<std::size_t>(s) * 2 + p].get_d();
    const int d = static_cast<int>(av.polynomial.size()) - 1;
    if (d < 1) continue;  // degenerate: every value solves the system
    Rational guess = simplest_rational_within(av.approx, 1e-9);
    if (sgn(eval(av.polynomial, guess)) == 0) {
      av.rational = true;
      av.exact = guess;
    } else if (d == 1) {
      av.rational = true;
      av.exact = -av.polynomial[0] / av.polynomial[1];
    } else if (d == 2) {
      const mpz_class a2 = av.polynomial[2].get_num(), b = av.polynomial[1].get_num(),
                      c0 = av.polynomial[0].get_num();
      mpz_class disc = b * b - 4 * a2 * c0;
      if (disc >= 0 && mpz_perfect_square_p(disc.get_mpz_t())) {
        mpz_class r;
        mpz_sqrt(r.get_mpz_t(), disc.get_mpz_t());
        Rational r1(-b + r, 2 * a2), r2(-b - r, 2 * a2);
        r1.canonicalize();
        r2.canonicalize();
        av.rational = true;
        av.exact = std::abs(r1.get_d() - av.approx) < std::abs(r2.get_d() - av.approx) ? r1 : r2;
      } else if (disc > 0) {
        av.proven_irrational = true;
        mpz_class k, f;
        square_part(disc, k, f);
        const double root = std::sqrt(disc.get_d());
        const double plus = (-b.get_d() + root) / (2 * a2.get_d()),
                     minus = (-b.get_d() - root) / (2 * a2.get_d());
        bool use_plus = std::abs(plus - av.approx) < std::abs(minus - av.approx);
        // (-b +- k sqrt(f)) / (2a), reduced by the common factor of -b, k and 2a.
        mpz_class g, den = 2 * a2, nb = -b;
        mpz_gcd(g.get_mpz_t(), nb.get_mpz_t(), k.get_mpz_t());
        mpz_gcd(g.get_mpz_t(), g.get_mpz_t(), den.get_mpz_t());
        nb /= g;
        k /= g;
        den /= g;
        std::string surd = (k == 1 ? "" : k.get_str() + " ") + "sqrt(" + f.get_str() + ")";
        std::string num = nb.get_str() + (use_plus ? " + " : " - ") + surd;
        av.closed_form = den == 1 ? num : "(" + num + ") / " + den.get_str();
      }
    }
    out.push_back(std::move(av));
  }
  return out;
}

}  // namespace nashgrid
