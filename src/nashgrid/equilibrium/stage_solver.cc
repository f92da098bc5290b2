#include "nashgrid/equilibrium/stage_solver.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>

#include "nashgrid/core/atomic_file.h"
#include "nashgrid/core/error.h"
#include "nashgrid/equilibrium/bimatrix.h"
#include "nashgrid/equilibrium/lemke_howson.h"
#include "nashgrid/equilibrium/lemke_howson_workspace.h"
#include "nashgrid/equilibrium/nfg_io.h"
#include "nashgrid/equilibrium/nplayer_solver.h"
#include "nashgrid/equilibrium/selection.h"
#include "nashgrid/equilibrium/verify.h"
#include "nashgrid/equilibrium/vertex_enumeration.h"
#include "nashgrid/equilibrium/vertex_search.h"

namespace nashgrid {

struct StageSolver::Workspace {
  std::vector<double> a, b;
  LemkeHowsonWorkspace lh;
  ExtremeEquilibriaWorkspace all;
  NormalFormGame<double> game;  // n != 2 players
  NplayerSolver nplayer;
};

StageSolver::StageSolver(SelectionRule rule) : rule_(rule), ws_(std::make_unique<Workspace>()) {}
StageSolver::~StageSolver() = default;
StageSolver::StageSolver(StageSolver&&) noexcept = default;
StageSolver& StageSolver::operator=(StageSolver&&) noexcept = default;

namespace {

// Each player's regret of (x, y) in the bimatrix game (a, b), and the two expected payoffs.
void bimatrix_regrets(const double* a, const double* b, int m, int n, const double* x, const double* y,
                      double& u0, double& u1, double& r0, double& r1) {
  double best0 = -INFINITY, best1 = -INFINITY;
  u0 = 0;
  u1 = 0;
  for (int i = 0; i < m; ++i) {
    double r = 0;
    for (int j = 0; j < n; ++j) r += a[i * n + j] * y[j];
    best0 = std::max(best0, r);
    u0 += x[i] * r;
  }
  for (int j = 0; j < n; ++j) {
    double c = 0;
    for (int i = 0; i < m; ++i) c += b[i * n + j] * x[i];
    best1 = std::max(best1, c);
    u1 += y[j] * c;
  }
  r0 = best0 - u0;
  r1 = best1 - u1;
}

// 1e-9 of one player's payoff range plus the rounding of the regret sums (a few ulps of the
// payoffs' magnitude). Per player: Nash value iteration produces stage games where one
// player's payoffs are ~1e-18 and the other's ~50, and a tolerance from the overall range
// would accept any strategy of the first.
double player_tolerance(const std::vector<double>& v) {
  const auto [lo, hi] = std::minmax_element(v.begin(), v.end());
  const double range = *hi - *lo, mag = std::max(std::abs(*lo), std::abs(*hi));
  return 1e-9 * (range > 0 ? range : 1.0) + 64 * 0x1p-52 * mag;
}

bool is_distribution(const double* p, int k) {
  double s = 0;
  for (int i = 0; i < k; ++i) {
    if (!(p[i] >= 0)) return false;
    s += p[i];
  }
  return std::abs(s - 1.0) <= 1e-12 * k;
}

Bimatrix<Rational> rational_game(const std::vector<double>& a, const std::vector<double>& b, int m, int n) {
  Bimatrix<Rational> g(m, n);
  for (std::size_t k = 0; k < a.size(); ++k) {
    g.a[k] = rational_from_double(a[k]);
    g.b[k] = rational_from_double(b[k]);
  }
  return g;
}

// Writes a stage game that could not be solved where it can be found again, and says where.
std::string write_unsolved(const NormalFormGame<double>& g) {
  std::uint64_t h = 0x9e3779b97f4a7c15ULL;
  for (double v : g.payoffs()) h = detail::mix(h, std::hash<double>{}(v));
  for (int k : g.num_actions()) h = detail::mix(h, static_cast<std::uint64_t>(k));
  try {
    char name[64];
    std::snprintf(name, sizeof name, "nashgrid-stage-game-%016llx.nfg", static_cast<unsigned long long>(h));
    const auto path = std::filesystem::temp_directory_path() / name;
    write_file_atomically(path, to_nfg(g));
    return "; the stage game is written to " + path.string();
  } catch (const std::exception& e) {
    return std::string("; the stage game could not be written: ") + e.what();
  }
}

}  // namespace

// n != 2: the pure equilibria in profile order, picked by the rule; if none, the n-player
// solver (simplicial subdivision, Newton on the support, regret check).
void StageSolver::solve_nplayer(std::span<const int> num_actions, std::span<const double> payoffs,
                                std::span<double> strategies, std::span<double> values, double tol) {
  Workspace& w = *ws_;
  if (!std::equal(num_actions.begin(), num_actions.end(), w.game.num_actions().begin(),
                  w.game.num_actions().end()))
    w.game = NormalFormGame<double>(std::vector<int>(num_actions.begin(), num_actions.end()));
  std::copy(payoffs.begin(), payoffs.end(), w.game.payoffs().begin());
  const NormalFormGame<double>& g = w.game;
  const int players = g.num_players();
  const auto pure = w.nplayer.pure_profiles(g);
  StrategyProfile<double> chosen;
  if (!pure.empty()) {
    const std::size_t k = pure[detail::select_index<double>(
        pure.size(), players, rule_, [&](std::size_t e, int p) { return g.payoff(pure[e], p); })];
    const auto a = g.profile(k);
    chosen.resize(players);
    for (int p = 0; p < players; ++p) {
      chosen[p].assign(g.num_actions(p), 0.0);
      chosen[p][a[p]] = 1;
    }
  } else {
    NplayerOptions opt;
    // Not the small supports first (nplayer_small_support.h): the first support that works
    // jumps between equilibria as the payoffs move, and Nash value iteration under first:0 on
    // three robots in an open 3x3 room then cycles (period 2, 10 states); the simplicial path
    // from the centroid follows one equilibrium as the stage game changes a little.
    opt.mixed_only = true;
    const NplayerResult r = w.nplayer.solve(g, opt);
    if (!r.found) {
      char what[160];
      std::snprintf(what, sizeof what,
                    "StageSolver: no equilibrium of the %d-player stage game verified (smallest regret %.3g "
                    "after %d restarts)",
                    players, r.max_regret, r.restarts);
      throw SolverError(what + write_unsolved(g));
    }
    chosen = r.strategies;
  }
  if (!is_nash(g, chosen, tol))
    throw SolverError("StageSolver: the " + std::to_string(players) + "-player equilibrium does not verify" +
                      write_unsolved(g));
  const auto u = expected_payoffs(g, chosen);
  std::size_t off = 0;
  for (int p = 0; p < players; ++p)
    for (double v : chosen[p]) strategies[off++] = v;
  for (int p = 0; p < players; ++p) values[p] = u[p];
}

void StageSolver::solve(std::span<const int> num_actions, std::span<const double> payoffs,
                        std::span<double> strategies, std::span<double> values) {
  const int players = static_cast<int>(num_actions.size());
  std::size_t profiles = 1, total_actions = 0;
  for (int k : num_actions) {
    if (k <= 0) throw Error("StageSolver: a player has no actions");
    profiles *= static_cast<std::size_t>(k);
    total_actions += static_cast<std::size_t>(k);
  }
  if (players == 0) throw Error("StageSolver: no players");
  if (payoffs.size() != profiles * players || strategies.size() != total_actions ||
      values.size() != static_cast<std::size_t>(players))
    throw Error("StageSolver: span sizes do not match the game");
  double lo = INFINITY, hi = -INFINITY;
  for (double v : payoffs) {
    if (!std::isfinite(v)) throw SolverError("StageSolver: payoff is not finite");
    lo = std::min(lo, v);
    hi = std::max(hi, v);
  }
  const double tol = 1e-9 * (hi - lo > 0 ? hi - lo : 1.0);

  if (players != 2) {
    solve_nplayer(num_actions, payoffs, strategies, values, tol);
    return;
  }

  const int m = num_actions[0], n = num_actions[1];
  Workspace& w = *ws_;
  w.a.resize(static_cast<std::size_t>(m) * n);
  w.b.resize(w.a.size());
  for (std::size_t k = 0; k < w.a.size(); ++k) {
    w.a[k] = payoffs[2 * k];
    w.b[k] = payoffs[2 * k + 1];
  }
  double* x = strategies.data();
  double* y = strategies.data() + m;
  double u0 = 0, u1 = 0;
  const double tol0 = player_tolerance(w.a), tol1 = player_tolerance(w.b);
  auto accept = [&]() {
    if (!is_distribution(x, m) || !is_distribution(y, n)) return false;
    double r0 = 0, r1 = 0;
    bimatrix_regrets(w.a.data(), w.b.data(), m, n, x, y, u0, u1, r0, r1);
    if (!(r0 <= tol0) || !(r1 <= tol1)) return false;
    values[0] = u0;
    values[1] = u1;
    return true;
  };

  if (rule_.kind == SelectionRule::Kind::kFirstFromLabel) {
    const int label = rule_.label % (m + n);
    if (w.lh.solve(w.a, w.b, m, n, label, {x, std::size_t(m)}, {y, std::size_t(n)}) && accept()) return;
    // Floating point failed to certify: solve exactly (each double is a rational) and round.
    const auto s = lemke_howson_exact_strategies(rational_game(w.a, w.b, m, n), label);
    for (int i = 0; i < m; ++i) x[i] = s[0][i].get_d();
    for (int j = 0; j < n; ++j) y[j] = s[1][j].get_d();
    if (accept()) return;
    throw SolverError("StageSolver: Lemke-Howson result does not verify");
  }

  const int count = w.all.solve(w.a, w.b, m, n);
  if (count > 0) {
    const std::size_t k =
        detail::select_index<double>(static_cast<std::size_t>(count), 2, rule_,
                                     [&](std::size_t e, int p) { return w.all.payoff(int(e), p); });
    const auto sx = w.all.row_strategy(int(k)), sy = w.all.col_strategy(int(k));
    std::copy(sx.begin(), sx.end(), x);
    std::copy(sy.begin(), sy.end(), y);
    if (accept()) return;
  }
  const auto eqs = extreme_equilibria(rational_game(w.a, w.b, m, n));
  if (!eqs.empty()) {
    const std::size_t k = select_equilibrium(eqs, rule_);
    for (int i = 0; i < m; ++i) x[i] = eqs[k].strategies[0][i].get_d();
    for (int j = 0; j < n; ++j) y[j] = eqs[k].strategies[1][j].get_d();
    if (accept()) return;
  }
  throw SolverError("StageSolver: no extreme equilibrium verifies");
}

}  // namespace nashgrid
