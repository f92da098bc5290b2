// n-player stage games (issue 11): one equilibrium of random 3- and 4-player games by the
// n-player solver (pure pass, simplicial subdivision with restarts, Newton on the support),
// against the method StageSolver used before it (every pure profile checked, then the support
// search) on the same games in the same run. Half the games have uniform payoffs in [0, 1),
// half are degenerate (payoffs in {0, 1}). Each benchmark reports per-game percentiles
// (median_us, p90_us, max_us) and, over the whole pool, how many games failed (no profile)
// and how many returned profiles did not verify by regret (1e-9 of the payoff range).
// NPLAYER_POOL=N (environment) sets the pool size (default 2000 games).
#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <cstdlib>

#include "nashgrid/core/random.h"
#include "nashgrid/equilibrium/nplayer_solver.h"
#include "nashgrid/equilibrium/nplayer_support.h"
#include "nashgrid/equilibrium/pure.h"
#include "nashgrid/equilibrium/verify.h"

namespace nashgrid {
namespace {

int pool_size(int fallback) {
  const char* e = std::getenv("NPLAYER_POOL");
  return e ? std::max(1, std::atoi(e)) : fallback;
}

std::vector<NormalFormGame<double>> games(const std::vector<int>& actions, int count, std::uint64_t seed) {
  Rng rng(seed);
  std::vector<NormalFormGame<double>> gs;
  for (int k = 0; k < count; ++k) {
    NormalFormGame<double> g(actions);
    for (double& x : g.payoffs()) x = k % 2 ? static_cast<double>(rng.uniform_int(2)) : rng.uniform01();
    gs.push_back(std::move(g));
  }
  return gs;
}

std::vector<int> shape(const benchmark::State& st) {
  return std::vector<int>(static_cast<std::size_t>(st.range(0)), static_cast<int>(st.range(1)));
}

double tolerance(const NormalFormGame<double>& g) {
  const auto [lo, hi] = std::minmax_element(g.payoffs().begin(), g.payoffs().end());
  return 1e-9 * (*hi - *lo > 0 ? *hi - *lo : 1.0);
}

// Times solve(g) on every game of the pool once per benchmark iteration; reports percentiles
// of the per-game times, failures and unverified profiles.
template <class Solve>
void run_pool(benchmark::State& st, const std::vector<NormalFormGame<double>>& gs, Solve&& solve) {
  std::vector<double> times;
  long failures = 0, unverified = 0;
  for (auto _ : st) {
    times.clear();
    failures = unverified = 0;
    for (const auto& g : gs) {
      const auto t0 = std::chrono::steady_clock::now();
      const auto s = solve(g);
      const auto t1 = std::chrono::steady_clock::now();
      times.push_back(std::chrono::duration<double, std::micro>(t1 - t0).count());
      if (s.empty())
        ++failures;
      else if (!is_nash(g, s, tolerance(g)))
        ++unverified;
    }
  }
  std::sort(times.begin(), times.end());
  st.counters["games"] = static_cast<double>(gs.size());
  st.counters["median_us"] = times[times.size() / 2];
  st.counters["p90_us"] = times[times.size() * 9 / 10];
  st.counters["max_us"] = times.back();
  st.counters["failures"] = static_cast<double>(failures);
  st.counters["unverified"] = static_cast<double>(unverified);
}

// The n-player solver, pure pass first (what StageSolver runs).
void BM_NplayerSolver(benchmark::State& st) {
  const auto gs = games(shape(st), pool_size(2000), 11);
  NplayerSolver solver;
  run_pool(st, gs, [&](const NormalFormGame<double>& g) { return solver.solve(g).strategies; });
}

// The same games, a mixed equilibrium asked for (no pure pass): the simplicial path always runs.
void BM_NplayerSolverMixed(benchmark::State& st) {
  const auto gs = games(shape(st), pool_size(2000), 11);
  NplayerSolver solver;
  NplayerOptions opt;
  opt.mixed_only = true;
  run_pool(st, gs, [&](const NormalFormGame<double>& g) { return solver.solve(g, opt).strategies; });
}

// The baseline: StageSolver's method before this solver (pure profiles checked one by one,
// then the support search for the first mixed equilibrium), on the first games of the pool.
void BM_BaselinePureThenSupportSearch(benchmark::State& st) {
  const auto gs = games(shape(st), std::min(pool_size(2000), static_cast<int>(st.range(2))), 11);
  run_pool(st, gs, [&](const NormalFormGame<double>& g) {
    auto eqs = pure_equilibria(g);
    if (eqs.empty()) {
      SupportSearchOptions opt;
      opt.skip_pure = true;
      eqs = support_search_equilibria(g, opt);
    }
    return eqs.empty() ? StrategyProfile<double>{} : eqs[0].strategies;
  });
}

// Arguments: players, actions per player (and for the baseline, how many games).
BENCHMARK(BM_NplayerSolver)
    ->Args({3, 4})
    ->Args({3, 6})
    ->Args({4, 4})
    ->Unit(benchmark::kMillisecond)
    ->Iterations(1);
BENCHMARK(BM_NplayerSolverMixed)
    ->Args({3, 4})
    ->Args({3, 6})
    ->Args({4, 4})
    ->Unit(benchmark::kMillisecond)
    ->Iterations(1);
BENCHMARK(BM_BaselinePureThenSupportSearch)
    ->Args({3, 4, 200})
    ->Args({3, 6, 20})
    ->Args({4, 4, 40})
    ->Unit(benchmark::kMillisecond)
    ->Iterations(1);

}  // namespace
}  // namespace nashgrid

BENCHMARK_MAIN();
