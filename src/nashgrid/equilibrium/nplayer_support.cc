#include "nashgrid/equilibrium/nplayer_support.h"

#include <algorithm>
#include <cmath>
#include <functional>

#include "nashgrid/core/odometer.h"
#include "nashgrid/core/random.h"
#include "nashgrid/equilibrium/support_enumeration.h"
#include "nashgrid/equilibrium/verify.h"

namespace nashgrid {

namespace {

// Solves J d = f in place by Gaussian elimination with partial pivoting; false if singular.
bool solve_linear(std::vector<double>& j, std::vector<double>& f, int n) {
  for (int c = 0; c < n; ++c) {
    int piv = c;
    for (int r = c + 1; r < n; ++r)
      if (std::abs(j[r * n + c]) > std::abs(j[piv * n + c])) piv = r;
    if (std::abs(j[piv * n + c]) < 1e-300) return false;
    if (piv != c) {
      for (int k = 0; k < n; ++k) std::swap(j[c * n + k], j[piv * n + k]);
      std::swap(f[c], f[piv]);
    }
    for (int r = c + 1; r < n; ++r) {
      const double m = j[r * n + c] / j[c * n + c];
      if (m == 0) continue;
      for (int k = c; k < n; ++k) j[r * n + k] -= m * j[c * n + k];
      f[r] -= m * f[c];
    }
  }
  for (int c = n - 1; c >= 0; --c) {
    double s = f[c];
    for (int k = c + 1; k < n; ++k) s -= j[c * n + k] * f[k];
    f[c] = s / j[c * n + c];
  }
  return true;
}

class SupportSystem {
 public:
  SupportSystem(const NormalFormGame<double>& g, const std::vector<std::vector<int>>& supports)
      : g_(g), s_(supports), n_(g.num_players()) {
    offset_.resize(n_ + 1, 0);
    for (int p = 0; p < n_; ++p) offset_[p + 1] = offset_[p] + static_cast<int>(s_[p].size());
    vars_ = offset_[n_] + n_;  // probabilities, then one value per player
    col_of_.assign(n_, {});
    for (int p = 0; p < n_; ++p) {
      col_of_[p].assign(g.num_actions(p), -1);
      for (std::size_t k = 0; k < s_[p].size(); ++k) col_of_[p][s_[p][k]] = offset_[p] + static_cast<int>(k);
    }
  }
  int size() const { return vars_; }

  // Residual f and Jacobian j at z.
  void evaluate(const std::vector<double>& z, std::vector<double>& f, std::vector<double>& j) const {
    f.assign(vars_, 0.0);
    j.assign(static_cast<std::size_t>(vars_) * vars_, 0.0);
    std::vector<int> a(n_, 0);
    for (std::size_t k = 0; k < g_.num_profiles(); ++k) {
      bool in = true;
      for (int p = 0; p < n_ && in; ++p) in = col_of_[p][a[p]] >= 0;
      if (in) {
        for (int p = 0; p < n_; ++p) {
          const int row = col_of_[p][a[p]];  // equation of (p, a_p)
          const double u = g_.payoff(k, p);
          double prod = 1;  // product over q != p
          for (int q = 0; q < n_; ++q)
            if (q != p) prod *= z[col_of_[q][a[q]]];
          f[row] += u * prod;
          for (int q = 0; q < n_; ++q) {
            if (q == p) continue;
            double pr = 1;
            for (int r = 0; r < n_; ++r)
              if (r != p && r != q) pr *= z[col_of_[r][a[r]]];
            j[static_cast<std::size_t>(row) * vars_ + col_of_[q][a[q]]] += u * pr;
          }
        }
      }
      g_.next_profile(a);
    }
    for (int p = 0; p < n_; ++p) {
      const int vcol = offset_[n_] + p;
      for (int k = offset_[p]; k < offset_[p + 1]; ++k) {
        f[k] -= z[vcol];
        j[static_cast<std::size_t>(k) * vars_ + vcol] = -1.0;
      }
      // normalization row, stored after the indifference rows
      const int row = offset_[n_] + p;
      double sum = -1.0;
      for (int k = offset_[p]; k < offset_[p + 1]; ++k) {
        sum += z[k];
        j[static_cast<std::size_t>(row) * vars_ + k] = 1.0;
      }
      f[row] = sum;
    }
  }

  StrategyProfile<double> profile(const std::vector<double>& z) const {
    StrategyProfile<double> s(n_);
    for (int p = 0; p < n_; ++p) {
      s[p].assign(g_.num_actions(p), 0.0);
      double sum = 0;
      for (std::size_t k = 0; k < s_[p].size(); ++k) sum += s[p][s_[p][k]] = std::max(0.0, z[offset_[p] + k]);
      if (sum > 0)
        for (double& v : s[p]) v /= sum;
    }
    return s;
  }
  int offset(int p) const { return offset_[p]; }

 private:
  const NormalFormGame<double>& g_;
  const std::vector<std::vector<int>>& s_;
  int n_, vars_ = 0;
  std::vector<int> offset_;
  std::vector<std::vector<int>> col_of_;
};

}  // namespace

std::vector<Equilibrium<double>> support_search_equilibria(const NormalFormGame<double>& game,
                                                           const SupportSearchOptions& opt) {
  return support_search(game, opt).equilibria;
}

SupportSearchResult support_search(const NormalFormGame<double>& game, const SupportSearchOptions& opt) {
  const int n = game.num_players();
  SupportSearchResult result;
  std::vector<Equilibrium<double>>& found = result.equilibria;
  if (n == 0) return result;
  double lo = 0, hi = 0;
  if (!game.payoffs().empty()) {
    lo = *std::min_element(game.payoffs().begin(), game.payoffs().end());
    hi = *std::max_element(game.payoffs().begin(), game.payoffs().end());
  }
  const double scale = hi - lo > 0 ? hi - lo : 1.0;
  const double tol = opt.tolerance * scale;
  Rng rng(opt.seed);
  std::size_t tried = 0;

  // Size profiles ordered by total, then imbalance, then lexicographically.
  std::vector<std::vector<int>> sizes;
  {
    std::vector<int> k(n, 0);  // support sizes minus one
    do {
      sizes.emplace_back(k.begin(), k.end());
      for (int& size : sizes.back()) ++size;
    } while (next_combination(std::span<int>(k), [&](int p) { return game.num_actions(p); }) >= 0);
    auto key = [](const std::vector<int>& v) {
      int sum = 0, mx = 0, mn = 1 << 30;
      for (int x : v) sum += x, mx = std::max(mx, x), mn = std::min(mn, x);
      return std::make_pair(sum, mx - mn);
    };
    std::stable_sort(sizes.begin(), sizes.end(),
                     [&](auto& a, auto& b) { return key(a) != key(b) ? key(a) < key(b) : a < b; });
  }

  std::vector<std::vector<std::vector<int>>> combos(n);
  std::vector<std::vector<int>> support(n);
  std::vector<double> z, f, j;
  for (const auto& k : sizes) {
    if (opt.skip_pure && std::all_of(k.begin(), k.end(), [](int x) { return x == 1; })) continue;
    for (int p = 0; p < n; ++p) detail::combinations(game.num_actions(p), k[p], combos[p]);
    std::vector<std::size_t> idx(n, 0);
    while (true) {
      for (int p = 0; p < n; ++p) support[p] = combos[p][idx[p]];
      if (tried == opt.max_support_profiles) {
        result.stopped = SupportSearchResult::Stop::kMaxSupportProfiles;
        return result;
      }
      if ((tried & 15) == 0 && tried > 0 && opt.deadline != std::chrono::steady_clock::time_point{} &&
          std::chrono::steady_clock::now() >= opt.deadline) {
        result.stopped = SupportSearchResult::Stop::kTimeLimit;
        return result;
      }
      result.support_profiles = ++tried;
      SupportSystem sys(game, support);
      const int m = sys.size();
      for (int start = 0; start < opt.newton_starts; ++start) {
        z.assign(m, 0.0);
        for (int p = 0; p < n; ++p) {
          double sum = 0;
          for (int a = 0; a < k[p]; ++a)
            sum += z[sys.offset(p) + a] = start == 0 ? 1.0 : 0.05 + rng.uniform01();
          for (int a = 0; a < k[p]; ++a) z[sys.offset(p) + a] /= sum;
        }
        bool converged = false;
        for (int it = 0; it < opt.newton_iterations; ++it) {
          sys.evaluate(z, f, j);
          // values: set each v_p to the mean supported payoff before the first step
          if (it == 0) {
            for (int p = 0; p < n; ++p) {
              double mean = 0;
              for (int a = 0; a < k[p]; ++a) mean += f[sys.offset(p) + a] + z[sys.offset(n) + p];
              z[sys.offset(n) + p] = mean / k[p];
            }
            sys.evaluate(z, f, j);
          }
          double norm = 0;
          for (double v : f) norm = std::max(norm, std::abs(v));
          if (norm <= 1e-13 * scale) {
            converged = true;
            break;
          }
          if (!solve_linear(j, f, m)) break;
          for (int t = 0; t < m; ++t) z[t] -= f[t];
          if (!std::all_of(z.begin(), z.end(), [](double v) { return std::isfinite(v); })) break;
        }
        if (!converged) continue;
        bool positive = true;
        for (int t = 0; t < sys.offset(n); ++t) positive = positive && z[t] > -1e-12;
        if (!positive) continue;
        Equilibrium<double> e;
        e.strategies = sys.profile(z);
        if (!is_nash(game, e.strategies, tol)) continue;
        bool dup = false;
        for (const auto& g : found) {
          bool same = true;
          for (int p = 0; p < n && same; ++p)
            for (std::size_t a = 0; a < g.strategies[p].size() && same; ++a)
              same = std::abs(g.strategies[p][a] - e.strategies[p][a]) <= 1e-9;
          dup = dup || same;
        }
        if (dup) break;
        e.payoffs = expected_payoffs(game, e.strategies);
        found.push_back(std::move(e));
        if (opt.max_equilibria != 0 && found.size() >= opt.max_equilibria) return result;
        break;
      }
      if (next_combination(std::span<std::size_t>(idx), [&](int p) { return combos[p].size(); }) < 0) break;
    }
  }
  return result;
}

}  // namespace nashgrid
