#include "nashgrid/equilibrium/support_enumeration.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <numeric>

#include "nashgrid/core/error.h"
#include "nashgrid/equilibrium/reverse_search.h"

namespace nashgrid {

namespace {

bool is_zero(double v, double tol) { return std::abs(v) <= tol; }
bool is_zero(const Rational& v, const Rational&) { return sgn(v) == 0; }
double magnitude(double v) { return std::abs(v); }
Rational magnitude(const Rational& v) { return abs(v); }

// Solves the square system M z = r (M row-major, n x n) in place; false if singular.
template <class T>
bool solve_square(std::vector<T>& m, std::vector<T>& r, int n, const T& tol) {
  for (int c = 0; c < n; ++c) {
    int piv = -1;
    for (int i = c; i < n; ++i)
      if (!is_zero(m[i * n + c], tol) && (piv < 0 || magnitude(m[i * n + c]) > magnitude(m[piv * n + c])))
        piv = i;
    if (piv < 0) return false;
    if (piv != c) {
      for (int k = 0; k < n; ++k) std::swap(m[c * n + k], m[piv * n + k]);
      std::swap(r[c], r[piv]);
    }
    for (int i = 0; i < n; ++i) {
      if (i == c || is_zero(m[i * n + c], T(0))) continue;
      const T f = m[i * n + c] / m[c * n + c];
      for (int k = c; k < n; ++k) m[i * n + k] -= f * m[c * n + k];
      r[i] -= f * r[c];
    }
  }
  for (int c = 0; c < n; ++c) r[c] /= m[c * n + c];
  return true;
}

// Mixed strategy of the player whose probabilities `on` make the other player indifferent
// among `other` under payoff(own, other): sum_a p_a M(a, b) = v for b in other, sum p = 1.
template <class T, class Payoff>
bool indifference(const std::vector<int>& on, const std::vector<int>& other, Payoff&& payoff, const T& tol,
                  std::vector<T>& p, T& value) {
  const int k = static_cast<int>(on.size());
  const int n = k + 1;  // unknowns p (k) and v
  std::vector<T> m(static_cast<std::size_t>(n) * n, T(0)), r(n, T(0));
  for (int e = 0; e < k; ++e) {
    for (int a = 0; a < k; ++a) m[e * n + a] = payoff(on[a], other[e]);
    m[e * n + k] = -1;
  }
  for (int a = 0; a < k; ++a) m[k * n + a] = 1;
  r[k] = 1;
  if (!solve_square(m, r, n, tol)) return false;
  p.assign(r.begin(), r.begin() + k);
  value = r[k];
  return true;
}

}  // namespace

void detail::combinations(int n, int k, std::vector<std::vector<int>>& out) {
  out.clear();
  std::vector<int> c(k);
  for (int i = 0; i < k; ++i) c[i] = i;
  while (true) {
    out.push_back(c);
    int i = k - 1;
    while (i >= 0 && c[i] == n - k + i) --i;
    if (i < 0) return;
    ++c[i];
    for (int j = i + 1; j < k; ++j) c[j] = c[j - 1] + 1;
  }
}

namespace {

// The next k-subset of {0, ..., n-1} after c (sorted) in lexicographic order; false after the
// last. In place: the subsets of a large side are never all held (C(30, 15) is 155 million).
bool next_subset(std::vector<int>& c, int n) {
  const int k = static_cast<int>(c.size());
  int i = k - 1;
  while (i >= 0 && c[i] == n - k + i) --i;
  if (i < 0) return false;
  ++c[i];
  for (int j = i + 1; j < k; ++j) c[j] = c[j - 1] + 1;
  return true;
}

template <class T>
std::vector<Equilibrium<T>> enumerate_supports(const Bimatrix<T>& g,
                                               std::chrono::steady_clock::time_point deadline) {
  const int m = g.rows, n = g.cols;
  if (m <= 0 || n <= 0) throw Error("support_enumeration: the game has no actions");
  T tol = T(0);
  if constexpr (std::is_same_v<T, double>) {
    double lo = INFINITY, hi = -INFINITY;
    for (const auto* v : {&g.a, &g.b})
      for (double x : *v) {
        if (!std::isfinite(x)) throw Error("support_enumeration: payoff is not finite");
        lo = std::min(lo, x);
        hi = std::max(hi, x);
      }
    tol = 1e-9 * (hi - lo > 0 ? hi - lo : 1.0);
  }
  std::vector<Equilibrium<T>> out;
  std::vector<T> x, y;
  T v = T(0), w = T(0);
  std::uint64_t pairs = 0;
  const bool bounded = deadline != std::chrono::steady_clock::time_point{};
  for (int k = 1; k <= std::min(m, n); ++k) {
    std::vector<int> I(k);
    std::iota(I.begin(), I.end(), 0);
    do {
      std::vector<int> J(k);
      std::iota(J.begin(), J.end(), 0);
      do {
        if (bounded && (++pairs & 63) == 0 && std::chrono::steady_clock::now() >= deadline) {
          if constexpr (std::is_same_v<T, Rational>) {
            EnumerationStopped stop("the support enumeration reached its time limit after " +
                                        std::to_string(pairs) + " pairs of supports",
                                    EnumerationStopped::kTimeLimit, pairs);
            stop.found = std::move(out);
            throw stop;
          }
        }
        // y on J makes the row player indifferent over I; x on I does it for the column over J.
        if (!indifference<T>(
                J, I, [&](int j, int i) { return g.A(i, j); }, tol, y, v))
          continue;
        if (!indifference<T>(
                I, J, [&](int i, int j) { return g.B(i, j); }, tol, x, w))
          continue;
        bool ok = true;
        for (const T& p : x) ok = ok && p > tol;
        for (const T& p : y) ok = ok && p > tol;
        if (!ok) continue;
        Equilibrium<T> e;
        e.strategies = {std::vector<T>(m, T(0)), std::vector<T>(n, T(0))};
        for (int a = 0; a < k; ++a) e.strategies[0][I[a]] = x[a];
        for (int b = 0; b < k; ++b) e.strategies[1][J[b]] = y[b];
        // best responses: no action outside the supports pays more
        for (int i = 0; i < m && ok; ++i) {
          T u = 0;
          for (int b = 0; b < k; ++b) u += g.A(i, J[b]) * y[b];
          ok = !(u > v + tol);
        }
        for (int j = 0; j < n && ok; ++j) {
          T u = 0;
          for (int a = 0; a < k; ++a) u += g.B(I[a], j) * x[a];
          ok = !(u > w + tol);
        }
        if (!ok) continue;
        e.payoffs = {v, w};
        out.push_back(std::move(e));
      } while (next_subset(J, n));
    } while (next_subset(I, m));
  }
  return out;
}

}  // namespace

template <class T>
std::vector<Equilibrium<T>> support_enumeration(const Bimatrix<T>& g) {
  return enumerate_supports(g, std::chrono::steady_clock::time_point{});
}

std::vector<Equilibrium<Rational>> support_enumeration(const Bimatrix<Rational>& g,
                                                       std::chrono::steady_clock::time_point deadline) {
  return enumerate_supports(g, deadline);
}

template std::vector<Equilibrium<double>> support_enumeration(const Bimatrix<double>&);
template std::vector<Equilibrium<Rational>> support_enumeration(const Bimatrix<Rational>&);

}  // namespace nashgrid
