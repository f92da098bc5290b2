#include "nashgrid/equilibrium/nplayer_solver.h"

#include <algorithm>
#include <cmath>

#include "nashgrid/core/error.h"
#include "nashgrid/core/random.h"
#include "nashgrid/equilibrium/nplayer_newton.h"
#include "nashgrid/equilibrium/verify.h"

namespace nashgrid {

namespace {

std::vector<std::vector<double>> unflatten(const NormalFormGame<double>& g, const std::vector<int>& off,
                                           const std::vector<double>& s) {
  std::vector<std::vector<double>> out(g.num_players());
  for (int p = 0; p < g.num_players(); ++p) out[p].assign(s.begin() + off[p], s.begin() + off[p + 1]);
  return out;
}

}  // namespace

NplayerResult NplayerSolver::solve(const NormalFormGame<double>& game, const NplayerOptions& opt) {
  using namespace nplayer;
  NplayerResult res;
  const int n = game.num_players();
  if (n == 0 || game.num_profiles() == 0) throw Error("n-player solver: empty game");
  for (double v : game.payoffs())
    if (!std::isfinite(v)) throw SolverError("n-player solver: payoff is not finite");
  const auto [lo, hi] = std::minmax_element(game.payoffs().begin(), game.payoffs().end());
  const double range = *hi - *lo > 0 ? *hi - *lo : 1.0;
  const double tol = opt.tolerance * range;
  const std::vector<int> off = action_offsets(game.num_actions());
  std::vector<double> u(off[n]);
  auto finish = [&](const std::vector<double>& s, double regret) {
    res.found = true;
    res.max_regret = regret;
    res.strategies = unflatten(game, off, s);
    deviation_values(game, off, s, u);
    res.payoffs.assign(n, 0.0);
    for (int p = 0; p < n; ++p)
      for (int a = off[p]; a < off[p + 1]; ++a) res.payoffs[p] += s[a] * u[a];
    return res;
  };

  if (!opt.mixed_only) {
    const auto pure = pure_.find(game);
    if (!pure.empty()) {
      const auto a = game.profile(pure[0]);
      std::vector<double> s(off[n], 0.0);
      for (int p = 0; p < n; ++p) s[off[p] + a[p]] = 1;
      res.pure = true;
      return finish(s, max_regret(game, off, s, u));
    }
  }

  // The small supports (nplayer_small_support.h): first when asked for; else once, when a
  // simplicial run first spends its pivot budget (a stall: some games keep every restart
  // sequence near a point of regret ~1e-5 for millions of pivots).
  bool small_tried = opt.small_supports;
  auto small_supports = [&] {
    std::vector<double> s;
    if (!small_.find(game, tol, 3, s)) return false;
    const double r = max_regret(game, off, s, u);
    if (!(r <= tol)) return false;
    res.small_support = true;
    finish(s, r);
    return true;
  };
  if (opt.small_supports && small_supports()) return res;

  std::vector<double> start(off[n]);
  for (int p = 0; p < n; ++p)
    for (int a = off[p]; a < off[p + 1]; ++a) start[a] = 1.0 / game.num_actions(p);
  std::vector<double> best_s, trial, fs(off[n]), scratch(off[n]);
  std::vector<char> support(off[n]);
  std::vector<std::vector<char>> tried;
  double best = INFINITY, delta = opt.initial_mesh;
  auto consider = [&](const std::vector<double>& s) {
    const double r = max_regret(game, off, s, u);
    if (r < best) {
      best = r;
      best_s = s;
    }
    return r <= tol;
  };
  auto try_support = [&](const std::vector<double>& from) {
    if (!support_newton(game, off, support, trial = from, range)) return false;
    res.newton = true;
    if (consider(trial)) return true;
    res.newton = false;
    return false;
  };
  // Sequences of restarts: the first from the centroid with the given step; when a run spends
  // its pivot budget (its start was far from an equilibrium and the finer mesh has far to go),
  // a new sequence starts on the coarse mesh from another interior point, with another step
  // of the projection map (another piecewise-linear approximation, another path), and four
  // times the budget per run (some paths on a fine mesh are long, not lost).
  static constexpr double kSteps[] = {1.0, 0.25, 4.0, 0.5, 2.0};
  Rng rng(0x5eed);
  int sequence = 0;
  double step = opt.step;
  long budget = opt.max_total_pivots;
  for (int restart = 0; restart < opt.max_restarts && budget > 0; ++restart) {
    if (opt.deadline != std::chrono::steady_clock::time_point{} &&
        std::chrono::steady_clock::now() >= opt.deadline) {
      res.out_of_time = true;
      break;
    }
    const SimplicialPath path =
        simpdiv_.run(game, start, delta, step,
                     std::min(opt.max_pivots << (2 * std::min(sequence, 8)), budget), opt.deadline);
    budget -= path.pivots;
    ++res.restarts;
    res.pivots += path.pivots;
    if (path.out_of_time) {
      res.out_of_time = true;
      break;
    }
    if (!path.ended) {
      // A run that spent its own budget, not the whole one (--max-pivots is a bound to keep).
      if (!small_tried && budget > 0) {
        small_tried = true;
        if (small_supports()) return res;
      }
      step = opt.step * kSteps[sequence++ % 5];
      for (int p = 0; p < n; ++p) {
        double sum = 0;
        for (int a = off[p]; a < off[p + 1]; ++a) sum += start[a] = 0.2 + rng.uniform01();
        for (int a = off[p]; a < off[p + 1]; ++a) start[a] /= sum;
      }
      delta = opt.initial_mesh;
      continue;
    }
    const std::vector<double>& s = path.s;
    if (consider(s)) return finish(best_s, best);
    // Support guesses, each tried once: the support of the projection map's image of s (for
    // a few step lengths), the actions s plays with probability above a fraction of the mesh,
    // and the near-best replies to s.
    deviation_values(game, off, s, u);
    tried.clear();
    auto guess = [&](auto&& in) {
      for (int p = 0; p < n; ++p) {
        bool any = false;
        for (int a = off[p]; a < off[p + 1]; ++a) any |= (support[a] = in(p, a)) != 0;
        if (!any) return false;
      }
      if (std::find(tried.begin(), tried.end(), support) != tried.end()) return false;
      tried.push_back(support);
      return try_support(s);
    };
    bool done = false;
    for (double step : {1.0, 4.0, 0.25}) {
      fs = s;
      for (int p = 0; p < n; ++p) {
        for (int a = off[p]; a < off[p + 1]; ++a) fs[a] += step * u[a] / range;
        project_to_simplex(&fs[off[p]], off[p + 1] - off[p], scratch.data());
      }
      if ((done = guess([&](int, int a) { return fs[a] > 0; }))) break;
    }
    for (double frac : {1.0, 0.25}) {
      if (done) break;
      done = guess([&](int, int a) { return s[a] > frac * delta; });
    }
    for (double gap : {0.5, 0.125}) {
      if (done) break;
      done = guess([&](int p, int a) {
        double mx = -INFINITY;
        for (int b = off[p]; b < off[p + 1]; ++b) mx = std::max(mx, u[b]);
        return u[a] >= mx - gap * delta * range;
      });
    }
    if (done) return finish(best_s, best);
    start = s;
    delta /= 2;
  }
  if (best <= tol) return finish(best_s, best);
  res.found = false;
  res.max_regret = best;
  if (!best_s.empty()) res.strategies = unflatten(game, off, best_s);
  return res;
}

namespace {

// The best rational approximation of x with denominator at most max_den (continued fractions).
Rational best_rational(double x, long max_den) {
  if (!std::isfinite(x)) return Rational(0);
  const Rational target = rational_from_double(x);
  mpz_class h0 = 0, h1 = 1, k0 = 1, k1 = 0;
  Rational rest = target;
  for (int it = 0; it < 64; ++it) {
    mpz_class a = rest.get_num() / rest.get_den();  // floor for positive; fine for our x >= 0
    if (rest < 0 && a * rest.get_den() != rest.get_num()) a -= 1;
    const mpz_class h2 = a * h1 + h0, k2 = a * k1 + k0;
    if (k2 > max_den) break;
    h0 = h1, h1 = h2, k0 = k1, k1 = k2;
    const Rational frac = rest - Rational(a);
    if (frac == 0) break;
    rest = 1 / frac;
  }
  if (k1 == 0) return target;
  Rational q(h1, k1);
  q.canonicalize();
  return q;
}

}  // namespace

NplayerCertificate certify(const NormalFormGame<Rational>& game,
                           const std::vector<std::vector<double>>& strategies) {
  NplayerCertificate c;
  const int n = game.num_players();
  if (static_cast<int>(strategies.size()) != n) throw Error("certify: wrong number of players");
  // First try: small-denominator rationals near the doubles, rescaled to sum to one.
  for (long max_den : {1000L, 1000000L}) {
    StrategyProfile<Rational> q(n);
    bool ok = true;
    for (int p = 0; p < n && ok; ++p) {
      Rational sum = 0;
      for (double v : strategies[p]) {
        q[p].push_back(best_rational(std::max(0.0, v), max_den));
        sum += q[p].back();
      }
      if (sum <= 0)
        ok = false;
      else
        for (auto& v : q[p]) v /= sum;
    }
    if (!ok) continue;
    const auto r = regrets(game, q);
    if (std::all_of(r.begin(), r.end(), [](const Rational& x) { return x == 0; })) {
      c.exact = true;
      c.profile = q;
      c.regret_bound = r;
      c.max_regret_bound = 0;
      return c;
    }
  }
  // Else: the doubles as exact rationals, each player's divided by its exact sum.
  StrategyProfile<Rational> q(n);
  for (int p = 0; p < n; ++p) {
    Rational sum = 0;
    for (double v : strategies[p]) {
      q[p].push_back(rational_from_double(std::max(0.0, v)));
      sum += q[p].back();
    }
    if (sum <= 0) throw Error("certify: a strategy has no probability");
    for (auto& v : q[p]) v /= sum;
  }
  c.regret_bound = regrets(game, q);
  c.profile = std::move(q);
  c.max_regret_bound = *std::max_element(c.regret_bound.begin(), c.regret_bound.end());
  return c;
}

}  // namespace nashgrid
