#include "nashgrid/equilibrium/nplayer_small_support.h"

#include <algorithm>
#include <cmath>

#include "nashgrid/core/odometer.h"
#include "nashgrid/equilibrium/support_enumeration.h"

namespace nashgrid::nplayer {

namespace {

// Coefficients of a polynomial of degree <= 2 in z, lowest first.
struct Quadratic {
  double c0 = 0, c1 = 0, c2 = 0;
};

// (a0 + a1 z)(b0 + b1 z).
Quadratic times(double a0, double a1, double b0, double b1) { return {a0 * b0, a0 * b1 + a1 * b0, a1 * b1}; }

// The real roots of q in [0, 1] (up to two, in `roots`); returns how many. An identically zero
// q (a continuum of solutions) gives the middle of the interval.
int unit_roots(const Quadratic& q, double roots[2]) {
  const double scale = std::max({std::abs(q.c0), std::abs(q.c1), std::abs(q.c2)});
  int k = 0;
  auto keep = [&](double z) {
    if (z >= -1e-12 && z <= 1 + 1e-12) roots[k++] = std::clamp(z, 0.0, 1.0);
  };
  if (!(scale > 0)) {
    roots[0] = 0.5;
    return 1;
  }
  if (std::abs(q.c2) <= 1e-12 * scale) {
    if (std::abs(q.c1) <= 1e-12 * scale) return 0;
    keep(-q.c0 / q.c1);
    return k;
  }
  const double disc = q.c1 * q.c1 - 4 * q.c2 * q.c0;
  if (disc < 0) return 0;
  const double h = -0.5 * (q.c1 + std::copysign(std::sqrt(disc), q.c1));
  keep(h / q.c2);
  if (h != 0) keep(q.c0 / h);
  return k;
}

// x in [0, 1] with a x + b = 0, or -1 when there is none; a and b both ~0 (every x solves it)
// gives 1/2.
double unit_root(double a, double b, double eps) {
  if (a == 0 || std::abs(a) <= 1e-14 * std::abs(b)) return std::abs(b) <= eps ? 0.5 : -1;
  const double x = -b / a;
  return x >= -1e-12 && x <= 1 + 1e-12 ? std::clamp(x, 0.0, 1.0) : -1;
}

}  // namespace

// u_i(first) - u_i(second) of mixer i (index into mixer_) when mixer j plays second_ if bit j
// of `bits` is set, first_ otherwise (bit i ignored), the pure players their actions.
double SmallSupportSearch::diff(int i, unsigned bits) const {
  const int c = static_cast<int>(mixer_.size());
  std::size_t k = 0;
  for (int p = 0; p < n_; ++p) k += static_cast<std::size_t>(first_[p]) * stride_[p];
  for (int j = 0; j < c; ++j)
    if (j != i && (bits >> j & 1u))
      k += static_cast<std::size_t>(second_[mixer_[j]] - first_[mixer_[j]]) * stride_[mixer_[j]];
  const int p = mixer_[i];
  const std::size_t kb = k + static_cast<std::size_t>(second_[p] - first_[p]) * stride_[p];
  const double* pay = g_->payoffs().data();
  return pay[k * n_ + p] - pay[kb * n_ + p];
}

// Every player's regret against the profile (x_ on first_ / second_) within the tolerance.
bool SmallSupportSearch::check_players() {
  const int c = static_cast<int>(mixer_.size());
  const double* pay = g_->payoffs().data();
  std::size_t base = 0;
  for (int p = 0; p < n_; ++p) base += static_cast<std::size_t>(first_[p]) * stride_[p];
  for (int q = 0; q < n_; ++q) {
    const int m = g_->num_actions(q);
    value_.assign(m, 0.0);
    const std::size_t bq = base - static_cast<std::size_t>(first_[q]) * stride_[q];
    for (unsigned bits = 0; bits < (1u << c); ++bits) {
      double prob = 1;
      std::size_t k = bq;
      bool skip = false;
      for (int j = 0; j < c; ++j) {
        const int r = mixer_[j];
        const bool second = bits >> j & 1u;
        if (r == q) {
          skip = second;  // q's own bit: count each profile of the others once
          continue;
        }
        prob *= second ? 1 - x_[r] : x_[r];
        if (second) k += static_cast<std::size_t>(second_[r] - first_[r]) * stride_[r];
      }
      if (skip || prob == 0) continue;
      for (int a = 0; a < m; ++a)
        value_[a] += prob * pay[(k + static_cast<std::size_t>(a) * stride_[q]) * n_ + q];
    }
    const double best = *std::max_element(value_.begin(), value_.end());
    const double mine =
        second_[q] < 0 ? value_[first_[q]] : x_[q] * value_[first_[q]] + (1 - x_[q]) * value_[second_[q]];
    if (!(best - mine <= tol_)) return false;
  }
  return true;
}

bool SmallSupportSearch::solve_one(int c) {
  if (c == 1) {
    const int p = mixer_[0];
    if (!(std::abs(diff(0, 0)) <= tol_)) return false;
    // The pure players' best replies bound p's probability x of first_[p]: each action b of q
    // pays x * alpha_b + (1 - x) * beta_b (p on first / second), at most what first_[q] pays.
    double lo = 0, hi = 1;
    const double* pay = g_->payoffs().data();
    std::size_t base = 0;
    for (int r = 0; r < n_; ++r) base += static_cast<std::size_t>(first_[r]) * stride_[r];
    const std::size_t shift = static_cast<std::size_t>(second_[p] - first_[p]) * stride_[p];
    for (int q = 0; q < n_ && lo <= hi; ++q) {
      if (q == p) continue;
      const std::size_t bq = base - static_cast<std::size_t>(first_[q]) * stride_[q];
      const double a0 = pay[(bq + static_cast<std::size_t>(first_[q]) * stride_[q]) * n_ + q];
      const double b0 = pay[(bq + static_cast<std::size_t>(first_[q]) * stride_[q] + shift) * n_ + q];
      for (int b = 0; b < g_->num_actions(q) && lo <= hi; ++b) {
        const double alpha = pay[(bq + static_cast<std::size_t>(b) * stride_[q]) * n_ + q] - a0;
        const double beta = pay[(bq + static_cast<std::size_t>(b) * stride_[q] + shift) * n_ + q] - b0;
        // beta + x (alpha - beta) <= 0
        const double slope = alpha - beta;
        if (slope > 0)
          hi = std::min(hi, -beta / slope);
        else if (slope < 0)
          lo = std::max(lo, -beta / slope);
        else if (beta > 0)
          return false;
      }
    }
    if (!(lo <= hi)) return false;
    x_[p] = 0.5 * (lo + hi);
    return check_players();
  }
  if (c == 2) {
    const int p = mixer_[0], q = mixer_[1];
    // D_p(x_q) = x_q d(q first) + (1 - x_q) d(q second) = 0, and the same for q.
    const double pa = diff(0, 0), pb = diff(0, 2u);
    const double xq = unit_root(pa - pb, pb, tol_);
    if (xq < 0) return false;
    const double qa = diff(1, 0), qb = diff(1, 1u);
    const double xp = unit_root(qa - qb, qb, tol_);
    if (xp < 0) return false;
    x_[p] = xp;
    x_[q] = xq;
    return check_players();
  }
  // c == 3: mixers P, Q, R with unknowns x, y, z. D_P(y, z) = p0 + p1 y + p2 z + p3 y z from
  // its values at the four corners (e_yz: 1 = first action), and likewise D_Q(x, z), D_R(x, y).
  auto bilinear = [&](int i, unsigned bit_u, unsigned bit_v, double k[4]) {
    const double e11 = diff(i, 0), e10 = diff(i, bit_v), e01 = diff(i, bit_u), e00 = diff(i, bit_u | bit_v);
    k[0] = e00;
    k[1] = e10 - e00;  // coefficient of the first unknown (u)
    k[2] = e01 - e00;  // of the second (v)
    k[3] = e11 - e10 - e01 + e00;
  };
  double pk[4], qk[4], rk[4];
  bilinear(0, 2u, 4u, pk);  // D_P(y, z)
  bilinear(1, 1u, 4u, qk);  // D_Q(x, z)
  bilinear(2, 1u, 2u, rk);  // D_R(x, y)
  // D_P = 0: y = -(p0 + p2 z) / (p1 + p3 z); D_Q = 0: x = -(q0 + q2 z) / (q1 + q3 z); then
  // D_R(x, y) (p1 + p3 z)(q1 + q3 z) = 0 is a quadratic in z.
  const Quadratic mm = times(qk[1], qk[3], pk[1], pk[3]), nm = times(qk[0], qk[2], pk[1], pk[3]),
                  mn = times(qk[1], qk[3], pk[0], pk[2]), nn = times(qk[0], qk[2], pk[0], pk[2]);
  const Quadratic poly{rk[0] * mm.c0 - rk[1] * nm.c0 - rk[2] * mn.c0 + rk[3] * nn.c0,
                       rk[0] * mm.c1 - rk[1] * nm.c1 - rk[2] * mn.c1 + rk[3] * nn.c1,
                       rk[0] * mm.c2 - rk[1] * nm.c2 - rk[2] * mn.c2 + rk[3] * nn.c2};
  double roots[2];
  const int k = unit_roots(poly, roots);
  for (int t = 0; t < k; ++t) {
    const double z = roots[t];
    const double my = pk[1] + pk[3] * z, mx = qk[1] + qk[3] * z;
    const double y = unit_root(my, pk[0] + pk[2] * z, tol_), x = unit_root(mx, qk[0] + qk[2] * z, tol_);
    if (x < 0 || y < 0) continue;
    x_[mixer_[0]] = x;
    x_[mixer_[1]] = y;
    x_[mixer_[2]] = z;
    if (check_players()) return true;
  }
  return false;
}

bool SmallSupportSearch::find(const NormalFormGame<double>& game, double tol, int max_mixers,
                              std::vector<double>& s) {
  g_ = &game;
  n_ = game.num_players();
  tol_ = tol;
  candidates_ = 0;
  stride_.assign(n_, 1);
  for (int p = n_ - 1; p > 0; --p)
    stride_[p - 1] = stride_[p] * static_cast<std::size_t>(game.num_actions(p));
  first_.assign(n_, 0);
  second_.assign(n_, -1);
  x_.assign(n_, 1.0);
  std::vector<std::vector<std::pair<int, int>>> pairs(n_);
  for (int p = 0; p < n_; ++p)
    for (int a = 0; a < game.num_actions(p); ++a)
      for (int b = a + 1; b < game.num_actions(p); ++b) pairs[p].emplace_back(a, b);
  std::vector<std::vector<int>> subsets;
  std::vector<int> digit(n_), radix(n_);
  std::vector<char> mixing(n_);
  for (int c = 1; c <= std::min({max_mixers, n_, 3}); ++c) {
    detail::combinations(n_, c, subsets);
    for (const auto& subset : subsets) {
      mixer_ = subset;
      std::fill(mixing.begin(), mixing.end(), 0);
      bool ok = true;
      for (int p : subset) {
        mixing[p] = 1;
        ok = ok && !pairs[p].empty();
      }
      if (!ok) continue;
      for (int p = 0; p < n_; ++p)
        radix[p] = mixing[p] ? static_cast<int>(pairs[p].size()) : game.num_actions(p);
      std::fill(digit.begin(), digit.end(), 0);
      do {
        ++candidates_;
        for (int p = 0; p < n_; ++p) {
          if (mixing[p]) {
            first_[p] = pairs[p][digit[p]].first;
            second_[p] = pairs[p][digit[p]].second;
          } else {
            first_[p] = digit[p];
            second_[p] = -1;
            x_[p] = 1;
          }
        }
        if (solve_one(c)) {
          const std::vector<int> off = [&] {
            std::vector<int> o(n_ + 1, 0);
            for (int p = 0; p < n_; ++p) o[p + 1] = o[p] + game.num_actions(p);
            return o;
          }();
          s.assign(off[n_], 0.0);
          for (int p = 0; p < n_; ++p) {
            s[off[p] + first_[p]] = x_[p];
            if (second_[p] >= 0) s[off[p] + second_[p]] = 1 - x_[p];
          }
          return true;
        }
      } while (next_combination(std::span<int>(digit), [&](int p) { return radix[p]; }) >= 0);
    }
  }
  return false;
}

}  // namespace nashgrid::nplayer
