#include "nashgrid/equilibrium/nplayer_newton.h"

#include <algorithm>
#include <cmath>
#include <functional>

#include "nashgrid/core/odometer.h"

namespace nashgrid::nplayer {

std::vector<int> action_offsets(const std::vector<int>& num_actions) {
  std::vector<int> off(num_actions.size() + 1, 0);
  for (std::size_t p = 0; p < num_actions.size(); ++p) off[p + 1] = off[p] + num_actions[p];
  return off;
}

void deviation_values(const NormalFormGame<double>& game, const std::vector<int>& off,
                      std::span<const double> s, std::span<double> u) {
  const int n = game.num_players();
  std::fill(u.begin(), u.end(), 0.0);
  const double* pay = game.payoffs().data();
  int a[32] = {0};
  double pre[33], suf[33];
  pre[0] = 1;
  for (int q = 0; q < n; ++q) pre[q + 1] = pre[q] * s[off[q]];
  const std::size_t profiles = game.num_profiles();
  for (std::size_t k = 0; k < profiles; ++k) {
    suf[n] = 1;
    for (int q = n; q-- > 0;) suf[q] = suf[q + 1] * s[off[q] + a[q]];
    for (int p = 0; p < n; ++p) u[off[p] + a[p]] += pay[k * n + p] * (pre[p] * suf[p + 1]);
    const int q = game.next_profile(std::span<int>(a, static_cast<std::size_t>(n)));
    if (q < 0) break;  // refresh the prefix products the step changed
    for (int r = q; r < n; ++r) pre[r + 1] = pre[r] * s[off[r] + a[r]];
  }
}

double max_regret(const NormalFormGame<double>& game, const std::vector<int>& off, std::span<const double> s,
                  std::span<double> u, std::span<double> per_player) {
  deviation_values(game, off, s, u);
  double worst = 0;
  for (int p = 0; p < game.num_players(); ++p) {
    double best = -INFINITY, avg = 0;
    for (int a = off[p]; a < off[p + 1]; ++a) {
      best = std::max(best, u[a]);
      avg += s[a] * u[a];
    }
    const double r = best - avg;
    if (!per_player.empty()) per_player[p] = r;
    if (!(r <= worst)) worst = r;  // NaN propagates as "not an equilibrium"
  }
  return worst;
}

void project_to_simplex(double* y, int k, double* scratch) {
  std::copy(y, y + k, scratch);
  std::sort(scratch, scratch + k, std::greater<double>());
  double sum = 0, theta = 0;
  for (int j = 0; j < k; ++j) {
    sum += scratch[j];
    const double t = (sum - 1.0) / (j + 1);
    if (scratch[j] - t > 0) theta = t;
  }
  for (int j = 0; j < k; ++j) y[j] = std::max(0.0, y[j] - theta);
}

namespace {

// Solves A x = b (A is n x n, row-major) by Gaussian elimination with partial pivoting, in
// place (b becomes x). False when a pivot is negligible against the matrix's scale.
bool gauss_solve(std::vector<double>& a, std::vector<double>& b, int n) {
  double scale = 0;
  for (double v : a) scale = std::max(scale, std::abs(v));
  if (!(scale > 0)) return false;
  for (int c = 0; c < n; ++c) {
    int piv = c;
    for (int r = c + 1; r < n; ++r)
      if (std::abs(a[r * n + c]) > std::abs(a[piv * n + c])) piv = r;
    if (!(std::abs(a[piv * n + c]) > 1e-13 * scale)) return false;
    if (piv != c) {
      for (int k = 0; k < n; ++k) std::swap(a[c * n + k], a[piv * n + k]);
      std::swap(b[c], b[piv]);
    }
    for (int r = c + 1; r < n; ++r) {
      const double m = a[r * n + c] / a[c * n + c];
      if (m == 0) continue;
      for (int k = c; k < n; ++k) a[r * n + k] -= m * a[c * n + k];
      b[r] -= m * b[c];
    }
  }
  for (int c = n - 1; c >= 0; --c) {
    double s = b[c];
    for (int k = c + 1; k < n; ++k) s -= a[c * n + k] * b[k];
    b[c] = s / a[c * n + c];
  }
  return true;
}

}  // namespace

bool support_newton(const NormalFormGame<double>& game, const std::vector<int>& off,
                    const std::vector<char>& support, std::vector<double>& s, double range,
                    const NewtonOptions& opt) {
  const int n = game.num_players();
  if (n > 32) return false;
  // Variables: the supported probabilities (in flat order), then v_0..v_{n-1}.
  std::vector<int> var(off[n], -1);
  std::vector<std::vector<int>> acts(n);
  int nv = 0;
  for (int p = 0; p < n; ++p) {
    for (int a = 0; a < game.num_actions(p); ++a)
      if (support[off[p] + a]) {
        var[off[p] + a] = nv++;
        acts[p].push_back(a);
      }
    if (acts[p].empty()) return false;
  }
  const int m = nv + n;
  std::vector<double> z(m, 0.0), f(m), j(static_cast<std::size_t>(m) * m), jt, rhs;
  for (int p = 0; p < n; ++p) {
    double sum = 0;
    for (int a : acts[p]) sum += std::max(0.0, s[off[p] + a]);
    for (int a : acts[p])
      z[var[off[p] + a]] =
          sum > 0 ? std::max(0.0, s[off[p] + a]) / sum : 1.0 / static_cast<double>(acts[p].size());
  }
  std::vector<std::size_t> stride(n, 1);
  for (int p = n - 1; p > 0; --p) stride[p - 1] = stride[p] * static_cast<std::size_t>(game.num_actions(p));
  const double* pay = game.payoffs().data();
  std::vector<int> idx(n), col(n);
  std::vector<double> pr(n);
  auto evaluate = [&](bool with_jacobian) {
    std::fill(f.begin(), f.end(), 0.0);
    if (with_jacobian) std::fill(j.begin(), j.end(), 0.0);
    std::fill(idx.begin(), idx.end(), 0);
    while (true) {
      std::size_t k = 0;
      for (int p = 0; p < n; ++p) {
        const int a = acts[p][idx[p]];
        k += static_cast<std::size_t>(a) * stride[p];
        col[p] = var[off[p] + a];
        pr[p] = z[col[p]];
      }
      for (int p = 0; p < n; ++p) {
        const double u = pay[k * n + p];
        double others = 1;
        for (int q = 0; q < n; ++q)
          if (q != p) others *= pr[q];
        f[col[p]] += u * others;
        if (!with_jacobian) continue;
        for (int q = 0; q < n; ++q) {
          if (q == p) continue;
          double rest = u;
          for (int r = 0; r < n; ++r)
            if (r != p && r != q) rest *= pr[r];
          j[static_cast<std::size_t>(col[p]) * m + col[q]] += rest;
        }
      }
      if (next_combination(std::span<int>(idx), [&](int p) { return acts[p].size(); }) < 0) break;
    }
    for (int p = 0; p < n; ++p) {
      const int vcol = nv + p;
      double sum = -1;
      for (int a : acts[p]) {
        const int c = var[off[p] + a];
        f[c] -= z[vcol];
        sum += z[c];
        if (with_jacobian) {
          j[static_cast<std::size_t>(c) * m + vcol] = -1;
          j[static_cast<std::size_t>(vcol) * m + c] = 1;
        }
      }
      f[vcol] = sum;
    }
  };
  // Start each v_p at p's mean supported payoff.
  evaluate(false);
  for (int p = 0; p < n; ++p) {
    double mean = 0;
    for (int a : acts[p]) mean += f[var[off[p] + a]];
    z[nv + p] = mean / static_cast<double>(acts[p].size());
  }
  const double scale = range > 0 ? range : 1.0;
  bool converged = false;
  for (int it = 0; it <= opt.iterations; ++it) {
    evaluate(true);
    double norm = 0;
    for (int r = 0; r < m; ++r) norm = std::max(norm, std::abs(f[r]) / (r < nv ? scale : 1.0));
    if (!std::isfinite(norm)) return false;
    if (norm <= opt.residual) {
      converged = true;
      break;
    }
    if (it == opt.iterations) break;
    rhs = f;
    jt = j;
    if (!gauss_solve(jt, rhs, m)) {
      // Levenberg-Marquardt: (J'J + mu I) d = J'f, for singular (degenerate) systems.
      std::vector<double> a(static_cast<std::size_t>(m) * m, 0.0), b(m, 0.0);
      double trace = 0;
      for (int r = 0; r < m; ++r)
        for (int c = 0; c < m; ++c) {
          double v = 0;
          for (int k = 0; k < m; ++k)
            v += j[static_cast<std::size_t>(k) * m + r] * j[static_cast<std::size_t>(k) * m + c];
          a[static_cast<std::size_t>(r) * m + c] = v;
        }
      for (int r = 0; r < m; ++r) {
        trace += a[static_cast<std::size_t>(r) * m + r];
        for (int k = 0; k < m; ++k) b[r] += j[static_cast<std::size_t>(k) * m + r] * f[k];
      }
      const double mu = 1e-10 * (trace > 0 ? trace : 1.0) / m;
      for (int r = 0; r < m; ++r) a[static_cast<std::size_t>(r) * m + r] += mu;
      if (!gauss_solve(a, b, m)) return false;
      rhs = b;
    }
    for (int r = 0; r < m; ++r) z[r] -= rhs[r];
  }
  if (!converged) return false;
  std::fill(s.begin(), s.end(), 0.0);
  for (int p = 0; p < n; ++p) {
    double sum = 0;
    for (int a : acts[p]) {
      const double v = z[var[off[p] + a]];
      if (!(v >= -1e-12)) return false;
      sum += s[off[p] + a] = std::max(0.0, v);
    }
    if (!(sum > 0)) return false;
    for (int a : acts[p]) s[off[p] + a] /= sum;
  }
  return true;
}

}  // namespace nashgrid::nplayer
