#include "nashgrid/equilibrium/linear_programs.h"

#if defined(__GLIBC__)
#include <malloc.h>
#endif

#include <ClpSimplex.hpp>
#include <ClpSolve.hpp>
#include <algorithm>
#include <cmath>
#include <optional>

#include "nashgrid/core/error.h"

namespace nashgrid {

namespace {

constexpr double kInf = 1e300;  // CLP treats |bound| >= 1e30 as infinite

// CLP builds a factorization of ~400 KB (blocks of 80-160 KB) for every program and frees it
// at the end; with glibc's defaults each such block was mapped and unmapped, or the heap grown
// and trimmed, per program: CE-Q learning spent 70% of its time in the kernel and in sysmalloc
// (3.5 page faults per step). On the first program, blocks up to 4 MiB are set to come from
// the heap and up to 16 MiB of free heap to be kept (process-wide; allocation only: no result
// changes), so a program reuses the last one's pages.
void keep_clp_blocks_in_heap() {
#if defined(__GLIBC__)
  static const bool done = [] {
    mallopt(M_MMAP_THRESHOLD, 4 << 20);
    mallopt(M_TRIM_THRESHOLD, 16 << 20);
    return true;
  }();
  (void)done;
#endif
}

// Never solved nor loaded: only copied from.
const ClpSimplex& pristine_clp_model() {
  thread_local const ClpSimplex model;
  return model;
}
thread_local bool new_clp_models = false;  // detail::use_new_clp_models

// min c^T z subject to row_lo <= M z <= row_hi, col_lo <= z <= col_hi; M dense row-major.
struct Lp {
  int vars = 0;
  std::vector<double> obj, col_lo, col_hi, row_lo, row_hi, m;  // m: rows x vars
  int add_var(double c, double lo, double hi) {
    obj.push_back(c);
    col_lo.push_back(lo);
    col_hi.push_back(hi);
    return vars++;
  }
  double* add_row(double lo, double hi) {
    row_lo.push_back(lo);
    row_hi.push_back(hi);
    m.resize(m.size() + vars, 0.0);
    return &m[m.size() - vars];
  }
  int rows() const { return static_cast<int>(row_lo.size()); }

  // Tries several CLP algorithms in turn and returns the first solution that CLP proves
  // optimal and `ok` accepts; if none is, the first that `ok` accepts anyway (a feasible
  // point is still a valid answer for the callers' verification); nullopt if nothing passes.
  // The retries exist because a single dual simplex run occasionally stops short (status
  // "not optimal") or ends slightly infeasible on the nearly degenerate stage games of
  // CE-Q learning, where many payoffs differ by a few ulps.
  template <class Ok>
  std::optional<std::vector<double>> solve(const Ok& ok) const {
    std::vector<CoinBigIndex> start{0};
    std::vector<int> index;
    std::vector<double> value;
    for (int v = 0; v < vars; ++v) {
      for (int r = 0; r < rows(); ++r) {
        const double x = m[static_cast<std::size_t>(r) * vars + v];
        // Coefficients are scaled to at most ~1; entries below 1e-11 are rounding noise of
        // nearly equal payoffs (Q-tables), and CLP's dual simplex reported a wrong "optimal"
        // vertex with 1e-13..1e-16 entries present. Dropping them moves each constraint by at
        // most 1e-11 per unit of probability; the callers verify the result on the true game.
        if (std::abs(x) > 1e-11) {
          index.push_back(r);
          value.push_back(x);
        }
      }
      start.push_back(static_cast<CoinBigIndex>(index.size()));
    }
    keep_clp_blocks_in_heap();
    std::optional<std::vector<double>> feasible;
    for (int attempt = 0; attempt < 8; ++attempt) {
      // A copy of an untouched model: the same start as a new ClpSimplex (a randomized test
      // checks the solutions bit for bit), without building CLP's message tables again for
      // every program (with the allocations, a quarter of a CE-Q step).
      std::optional<ClpSimplex> made;
      if (new_clp_models)
        made.emplace();
      else
        made.emplace(pristine_clp_model());
      ClpSimplex& model = *made;
      model.setLogLevel(0);
      // Tighter than CLP's default 1e-7, so that the clipped and renormalized solution still
      // passes the regret check at 1e-7 of the payoff range (payoffs are scaled to range 1).
      const double tol = attempt < 7 ? 1e-10 : 1e-9;
      model.setPrimalTolerance(tol);
      model.setDualTolerance(tol);
      model.loadProblem(vars, rows(), start.data(), index.data(), value.data(), col_lo.data(), col_hi.data(),
                        obj.data(), row_lo.data(), row_hi.data());
      switch (attempt) {
        // The callers already scale every coefficient into [-1, 1]. CLP's own scaling on top
        // of that was seen to end "proven optimal" at a worse vertex on games mixing payoff
        // magnitudes (a 2x3 game with payoffs -3e5 .. 50 whose best CE differs from the one
        // found by 3e-6 of the range), so unscaled runs come first.
        case 0:
          model.scaling(0);
          model.dual();
          break;
        case 1:
          model.scaling(0);
          model.primal();
          break;
        case 2:
          model.dual();
          break;
        case 3:
          model.primal();
          break;
        case 4: {
          ClpSolve o;
          o.setSolveType(ClpSolve::useDual);
          o.setPresolveType(ClpSolve::presolveOn);
          model.initialSolve(o);
          break;
        }
        case 5: {
          ClpSolve o;
          o.setSolveType(ClpSolve::usePrimal);
          o.setPresolveType(ClpSolve::presolveOn);
          model.initialSolve(o);
          break;
        }
        case 6: {
          ClpSolve o;
          o.setSolveType(ClpSolve::useBarrier);
          o.setPresolveType(ClpSolve::presolveOff);
          model.initialSolve(o);
          break;
        }
        default:  // no scaling, looser tolerance: the last resort
          model.scaling(0);
          model.dual();
          if (!model.isProvenOptimal()) model.primal();
          break;
      }
      const double* z = model.getColSolution();
      if (z == nullptr) continue;
      std::vector<double> sol(z, z + vars);
      bool good = false;
      try {
        good = ok(sol);
      } catch (const SolverError&) {
        good = false;
      }
      if (!good) continue;
      if (model.isProvenOptimal()) return sol;
      if (!feasible) feasible = std::move(sol);
    }
    return feasible;
  }
};

void check_finite(const NormalFormGame<double>& g, const char* who) {
  for (double v : g.payoffs())
    if (!std::isfinite(v)) throw Error(std::string(who) + ": payoff is not finite");
  if (g.num_players() == 0) throw Error(std::string(who) + ": no players");
}

std::vector<double> clean_distribution(const double* z, int k) {
  std::vector<double> p(z, z + k);
  double s = 0;
  for (double& v : p) s += v = std::max(0.0, v);
  if (!(s > 0)) throw SolverError("LP returned no probability mass");
  for (double& v : p) v /= s;
  return p;
}

// Index of the profile equal to k but with player p's action replaced by b.
struct Profiles {
  const NormalFormGame<double>& g;
  std::vector<std::size_t> stride;
  explicit Profiles(const NormalFormGame<double>& game) : g(game), stride(game.num_players(), 1) {
    for (int p = g.num_players() - 1; p > 0; --p) stride[p - 1] = stride[p] * g.num_actions(p);
  }
  int action(std::size_t k, int p) const { return static_cast<int>((k / stride[p]) % g.num_actions(p)); }
  std::size_t with(std::size_t k, int p, int b) const { return k + (b - action(k, p)) * stride[p]; }
  // Calls f(q) for every profile q in which player p plays a, in increasing order of q (the
  // order of a loop over all profiles that skips the others, without a division per profile).
  template <class F>
  void for_each_with(int p, int a, F&& f) const {
    const std::size_t s = stride[p], period = s * static_cast<std::size_t>(g.num_actions(p));
    for (std::size_t base = static_cast<std::size_t>(a) * s; base < g.num_profiles(); base += period)
      for (std::size_t q = base; q < base + s; ++q) f(q);
  }
};

double payoff_scale(const NormalFormGame<double>& g) {
  double lo = 0, hi = 0;
  if (!g.payoffs().empty()) {
    lo = *std::min_element(g.payoffs().begin(), g.payoffs().end());
    hi = *std::max_element(g.payoffs().begin(), g.payoffs().end());
  }
  return hi - lo > 0 ? hi - lo : 1.0;
}

double payoff_min(const NormalFormGame<double>& g) {
  return g.payoffs().empty() ? 0.0 : *std::min_element(g.payoffs().begin(), g.payoffs().end());
}

double payoff_magnitude(const NormalFormGame<double>& g) {
  double m = 0;
  for (double v : g.payoffs()) m = std::max(m, std::abs(v));
  return m;
}

// The CE / CCE polytope with the objective; one LP (republican: one per player, best kept).
std::vector<double> correlated(const NormalFormGame<double>& g, CeObjective obj, int player, bool coarse) {
  check_finite(g, coarse ? "coarse_correlated_equilibrium" : "correlated_equilibrium");
  const int n = g.num_players();
  if (obj == CeObjective::kLibertarian && (player < 0 || player >= n))
    throw Error("correlated_equilibrium: libertarian player " + std::to_string(player) + " out of range");
  if (obj == CeObjective::kRepublican) {
    // A later player's program wins only by more than 1e-9 of the payoff range (ties keep the
    // lowest player); an absolute margin would ignore real differences in games whose payoffs
    // are all tiny.
    std::vector<double> best;
    double best_value = -INFINITY;
    const double margin = 1e-9 * payoff_scale(g);
    for (int p = 0; p < n; ++p) {
      auto d = correlated(g, CeObjective::kLibertarian, p, coarse);
      const double v = expected_payoffs(g, d)[p];
      if (best.empty() || v > best_value + margin) {
        best_value = v;
        best = std::move(d);
      }
    }
    return best;
  }
  const std::size_t k = g.num_profiles();
  const Profiles pr(g);
  // One common positive affine map u -> (u - lo) / scale for every player's payoffs: it keeps
  // the CE polytope and the argmax of every objective (the shift changes each objective by a
  // constant because the probabilities sum to 1), and puts the LP's coefficients in [-1, 1].
  // Without the shift, payoffs like 48.97 +- 3e-4 gave objective coefficients ~1e5 next to
  // constraint coefficients ~1 and CLP failed (not optimal, or slightly infeasible results).
  // Per-player maps are not allowed: they would change the utilitarian and egalitarian objectives.
  const double scale = payoff_scale(g);
  const double lo = payoff_min(g);
  Lp lp;
  for (std::size_t q = 0; q < k; ++q) {
    double c = 0;
    if (obj == CeObjective::kUtilitarian)
      for (int p = 0; p < n; ++p) c -= (g.payoff(q, p) - lo) / scale;
    if (obj == CeObjective::kLibertarian) c = -(g.payoff(q, player) - lo) / scale;
    lp.add_var(c, 0.0, kInf);
  }
  int t = -1;
  if (obj == CeObjective::kEgalitarian) t = lp.add_var(-1.0, -kInf, kInf);
  double* sum = lp.add_row(1.0, 1.0);
  for (std::size_t q = 0; q < k; ++q) sum[q] = 1.0;
  for (int p = 0; p < n; ++p) {
    const int na = g.num_actions(p);
    if (coarse) {
      for (int b = 0; b < na; ++b) {  // sum_q pi(q) (u_p(b, q_-p) - u_p(q)) <= 0
        double* row = lp.add_row(-kInf, 0.0);
        for (std::size_t q = 0; q < k; ++q) row[q] = (g.payoff(pr.with(q, p, b), p) - g.payoff(q, p)) / scale;
      }
    } else {
      for (int a = 0; a < na; ++a)
        for (int b = 0; b < na; ++b) {
          if (a == b) continue;  // sum_{q: q_p = a} pi(q) (u_p(b, q_-p) - u_p(q)) <= 0
          double* row = lp.add_row(-kInf, 0.0);
          const std::size_t to_b = static_cast<std::size_t>(b) * pr.stride[p];
          const std::size_t from_a = static_cast<std::size_t>(a) * pr.stride[p];
          pr.for_each_with(p, a, [&](std::size_t q) {
            row[q] = (g.payoff(q - from_a + to_b, p) - g.payoff(q, p)) / scale;
          });
        }
    }
    if (t >= 0) {  // t <= sum_q pi(q) u_p(q)
      double* row = lp.add_row(-kInf, 0.0);
      row[t] = 1.0;
      for (std::size_t q = 0; q < k; ++q) row[q] = -(g.payoff(q, p) - lo) / scale;
    }
  }
  // Judged on the original payoffs: 1e-7 of the payoff range, plus the rounding of the
  // regret sums (a few ulps of the payoffs' magnitude).
  const double tol = 1e-7 * scale + 64 * 0x1p-52 * payoff_magnitude(g);
  std::vector<double> d;
  const auto z = lp.solve([&](const std::vector<double>& sol) {
    d = clean_distribution(sol.data(), static_cast<int>(k));
    const double regret = coarse ? coarse_correlated_regret(g, d) : correlated_regret(g, d);
    return regret <= tol;
  });
  if (!z)
    throw SolverError(
        std::string(coarse ? "coarse " : "") +
        "correlated equilibrium LP: no CLP algorithm gave a distribution within regret tolerance");
  return clean_distribution(z->data(), static_cast<int>(k));
}

}  // namespace

namespace detail {
void use_new_clp_models(bool on) { new_clp_models = on; }
}  // namespace detail

ZeroSumSolution solve_zero_sum(const NormalFormGame<double>& g) {
  check_finite(g, "solve_zero_sum");
  if (g.num_players() != 2) throw Error("solve_zero_sum: two players only");
  const int m = g.num_actions(0), n = g.num_actions(1);
  const double scale = payoff_scale(g);
  auto a = [&](int i, int j) { return g.payoff(static_cast<std::size_t>(i) * n + j, 0) / scale; };
  ZeroSumSolution s;
  {  // max v: v <= sum_i x_i A_ij for every j
    Lp lp;
    for (int i = 0; i < m; ++i) lp.add_var(0.0, 0.0, kInf);
    const int v = lp.add_var(-1.0, -kInf, kInf);
    double* sum = lp.add_row(1.0, 1.0);
    for (int i = 0; i < m; ++i) sum[i] = 1.0;
    for (int j = 0; j < n; ++j) {
      double* row = lp.add_row(-kInf, 0.0);
      row[v] = 1.0;
      for (int i = 0; i < m; ++i) row[i] = -a(i, j);
    }
    const auto z = lp.solve([](const std::vector<double>&) { return true; });
    if (!z) throw SolverError("solve_zero_sum: LP not solved");
    s.row = clean_distribution(z->data(), m);
  }
  {  // min w: sum_j A_ij y_j <= w for every i
    Lp lp;
    for (int j = 0; j < n; ++j) lp.add_var(0.0, 0.0, kInf);
    const int w = lp.add_var(1.0, -kInf, kInf);
    double* sum = lp.add_row(1.0, 1.0);
    for (int j = 0; j < n; ++j) sum[j] = 1.0;
    for (int i = 0; i < m; ++i) {
      double* row = lp.add_row(-kInf, 0.0);
      row[w] = -1.0;
      for (int j = 0; j < n; ++j) row[j] = a(i, j);
    }
    const auto z = lp.solve([](const std::vector<double>&) { return true; });
    if (!z) throw SolverError("solve_zero_sum: LP not solved");
    s.col = clean_distribution(z->data(), n);
  }
  // The value from the strategies themselves: the row's guaranteed payoff.
  double guaranteed = INFINITY, conceded = -INFINITY;
  for (int j = 0; j < n; ++j) {
    double u = 0;
    for (int i = 0; i < m; ++i) u += s.row[i] * g.payoff(static_cast<std::size_t>(i) * n + j, 0);
    guaranteed = std::min(guaranteed, u);
  }
  for (int i = 0; i < m; ++i) {
    double u = 0;
    for (int j = 0; j < n; ++j) u += s.col[j] * g.payoff(static_cast<std::size_t>(i) * n + j, 0);
    conceded = std::max(conceded, u);
  }
  if (!(conceded - guaranteed <= 1e-7 * scale))
    throw SolverError("solve_zero_sum: minimax strategies disagree");
  s.value = 0.5 * (guaranteed + conceded);
  return s;
}

CoalitionMaximin coalition_maximin(const NormalFormGame<double>& g, int player) {
  check_finite(g, "coalition_maximin");
  if (player < 0 || player >= g.num_players())
    throw Error("coalition_maximin: player " + std::to_string(player) + " out of range");
  const Profiles pr(g);
  const int m = g.num_actions(player);
  const std::size_t k = g.num_profiles();
  // The coalition's joint actions are the profiles in which player plays its first action.
  std::vector<std::size_t> replies;
  for (std::size_t q = 0; q < k; ++q)
    if (pr.action(q, player) == 0) replies.push_back(q);
  const double scale = payoff_scale(g), lo = payoff_min(g);
  auto u = [&](std::size_t reply, int a) { return g.payoff(pr.with(reply, player, a), player); };
  Lp lp;  // max v: v <= sum_a x_a (u(a, b) - lo) / scale for every coalition action b
  for (int a = 0; a < m; ++a) lp.add_var(0.0, 0.0, kInf);
  const int v = lp.add_var(-1.0, -kInf, kInf);
  double* sum = lp.add_row(1.0, 1.0);
  for (int a = 0; a < m; ++a) sum[a] = 1.0;
  for (std::size_t b : replies) {
    double* row = lp.add_row(-kInf, 0.0);
    row[v] = 1.0;
    for (int a = 0; a < m; ++a) row[a] = -(u(b, a) - lo) / scale;
  }
  const auto z = lp.solve([](const std::vector<double>&) { return true; });
  if (!z) throw SolverError("coalition_maximin: LP not solved");
  CoalitionMaximin out;
  out.strategy = clean_distribution(z->data(), m);
  // The value the strategy guarantees, on the original payoffs.
  out.value = INFINITY;
  for (std::size_t b : replies) {
    double w = 0;
    for (int a = 0; a < m; ++a) w += out.strategy[a] * u(b, a);
    out.value = std::min(out.value, w);
  }
  return out;
}

std::vector<double> correlated_equilibrium(const NormalFormGame<double>& game, CeObjective objective,
                                           int player) {
  return correlated(game, objective, player, false);
}

std::vector<double> coarse_correlated_equilibrium(const NormalFormGame<double>& game, CeObjective objective,
                                                  int player) {
  return correlated(game, objective, player, true);
}

std::vector<double> expected_payoffs(const NormalFormGame<double>& g, const std::vector<double>& d) {
  std::vector<double> u(g.num_players(), 0.0);
  for (std::size_t q = 0; q < g.num_profiles(); ++q)
    for (int p = 0; p < g.num_players(); ++p) u[p] += d[q] * g.payoff(q, p);
  return u;
}

double correlated_regret(const NormalFormGame<double>& g, const std::vector<double>& d) {
  const Profiles pr(g);
  double worst = 0;
  for (int p = 0; p < g.num_players(); ++p)
    for (int a = 0; a < g.num_actions(p); ++a)
      for (int b = 0; b < g.num_actions(p); ++b) {
        // The profiles with p at a in increasing order: the same sum, term by term, as a loop
        // over every profile that skips the others.
        const std::size_t to_b = static_cast<std::size_t>(b) * pr.stride[p];
        const std::size_t from_a = static_cast<std::size_t>(a) * pr.stride[p];
        double gain = 0;
        pr.for_each_with(
            p, a, [&](std::size_t q) { gain += d[q] * (g.payoff(q - from_a + to_b, p) - g.payoff(q, p)); });
        worst = std::max(worst, gain);
      }
  return worst;
}

double coarse_correlated_regret(const NormalFormGame<double>& g, const std::vector<double>& d) {
  const Profiles pr(g);
  double worst = 0;
  for (int p = 0; p < g.num_players(); ++p)
    for (int b = 0; b < g.num_actions(p); ++b) {
      double gain = 0;
      for (std::size_t q = 0; q < g.num_profiles(); ++q)
        gain += d[q] * (g.payoff(pr.with(q, p, b), p) - g.payoff(q, p));
      worst = std::max(worst, gain);
    }
  return worst;
}

}  // namespace nashgrid
