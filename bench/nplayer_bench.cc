// n-player stage games (issue 11): one equilibrium of random 3- and 4-player games by the
// n-player solver (pure pass, small supports in closed form, simplicial subdivision with
// restarts, Newton on the support),
// against the method StageSolver used before it (every pure profile checked, then the support
// search) on the same games in the same run. Half the games have uniform payoffs in [0, 1),
// half are degenerate (payoffs in {0, 1}). Each benchmark reports per-game percentiles
// (median_us, p90_us, max_us) and, over the whole pool, how many games failed (no profile)
// and how many returned profiles did not verify by regret (1e-9 of the payoff range); the
// cpu_* counters are the same percentiles of this thread's CPU time per game.
// NPLAYER_DUMP=DIR writes every failed or unverified game there as .nfg.
// NPLAYER_POOL=N (environment) sets the pool size (default 2000 games; the games are drawn one
// at a time, so NPLAYER_POOL=100000 needs no more memory than 2000).
#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <ctime>
#include <fstream>
#include <string>

#include "nashgrid/core/random.h"
#include "nashgrid/equilibrium/nfg_io.h"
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

// The pool, drawn game after game from one generator (so a pool of 10^5 games is never held
// in memory): game k has uniform payoffs in [0, 1) for even k, payoffs in {0, 1} for odd k.
class GamePool {
 public:
  GamePool(std::vector<int> actions, int count, std::uint64_t seed)
      : actions_(std::move(actions)), count_(count), seed_(seed) {}
  int size() const { return count_; }
  // Calls f(game, degenerate) for every game of the pool, in order.
  template <class F>
  void each(F&& f) const {
    Rng rng(seed_);
    NormalFormGame<double> g(actions_);
    for (int k = 0; k < count_; ++k) {
      for (double& x : g.payoffs()) x = k % 2 ? static_cast<double>(rng.uniform_int(2)) : rng.uniform01();
      f(g, k);
    }
  }

 private:
  std::vector<int> actions_;
  int count_;
  std::uint64_t seed_;
};

std::vector<int> shape(const benchmark::State& st) {
  return std::vector<int>(static_cast<std::size_t>(st.range(0)), static_cast<int>(st.range(1)));
}

double tolerance(const NormalFormGame<double>& g) {
  const auto [lo, hi] = std::minmax_element(g.payoffs().begin(), g.payoffs().end());
  return 1e-9 * (*hi - *lo > 0 ? *hi - *lo : 1.0);
}

// Times solve(g) on every game of the pool once per benchmark iteration; reports percentiles
// of the per-game times, failures and unverified profiles.
// This thread's CPU time in microseconds: on a shared machine the per-game wall times of a
// loaded run are upper bounds, the CPU times what the solver itself took.
double thread_cpu_us() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) * 1e6 + static_cast<double>(ts.tv_nsec) * 1e-3;
}

template <class Solve>
void run_pool(benchmark::State& st, const GamePool& pool, const std::string& label, Solve&& solve) {
  std::vector<double> times, cpu;
  long failures = 0, unverified = 0, degenerate = 0;
  for (auto _ : st) {
    times.clear();
    cpu.clear();
    failures = unverified = degenerate = 0;
    pool.each([&](const NormalFormGame<double>& g, int k) {
      const bool binary = k % 2 == 1;
      const double c0 = thread_cpu_us();
      const auto t0 = std::chrono::steady_clock::now();
      const auto s = solve(g);
      const auto t1 = std::chrono::steady_clock::now();
      cpu.push_back(thread_cpu_us() - c0);
      times.push_back(std::chrono::duration<double, std::micro>(t1 - t0).count());
      degenerate += binary;
      const bool failed = s.empty(), bad = !failed && !is_nash(g, s, tolerance(g));
      failures += failed;
      unverified += bad;
      if ((failed || bad) && std::getenv("NPLAYER_DUMP")) {
        // NPLAYER_DUMP=DIR: every failed or unverified game as DIR/<benchmark>_<k>.nfg.
        std::string name = label;
        for (int p = 0; p < g.num_players(); ++p) name += (p ? "x" : "_") + std::to_string(g.num_actions(p));
        std::ofstream(std::string(std::getenv("NPLAYER_DUMP")) + "/" + name + "_" + std::to_string(k) +
                      ".nfg")
            << to_nfg(g);
      }
    });
  }
  std::sort(times.begin(), times.end());
  std::sort(cpu.begin(), cpu.end());
  double total = 0, total_cpu = 0;
  for (double t : times) total += t;
  for (double t : cpu) total_cpu += t;
  st.counters["games"] = static_cast<double>(times.size());
  st.counters["degenerate"] = static_cast<double>(degenerate);
  st.counters["median_us"] = times[times.size() / 2];
  st.counters["mean_us"] = total / static_cast<double>(times.size());
  st.counters["p90_us"] = times[times.size() * 9 / 10];
  st.counters["p99_us"] = times[times.size() * 99 / 100];
  st.counters["max_us"] = times.back();
  st.counters["cpu_median_us"] = cpu[cpu.size() / 2];
  st.counters["cpu_mean_us"] = total_cpu / static_cast<double>(cpu.size());
  st.counters["cpu_p99_us"] = cpu[cpu.size() * 99 / 100];
  st.counters["cpu_max_us"] = cpu.back();
  st.counters["failures"] = static_cast<double>(failures);
  st.counters["unverified"] = static_cast<double>(unverified);
}

// The n-player solver, pure pass first (what StageSolver runs).
void BM_NplayerSolver(benchmark::State& st) {
  const GamePool gs(shape(st), pool_size(2000), 11);
  NplayerSolver solver;
  run_pool(st, gs, "solver", [&](const NormalFormGame<double>& g) {
    auto r = solver.solve(g);
    return r.found ? r.strategies : StrategyProfile<double>{};  // found = false: a failure
  });
}

// The same games, a mixed equilibrium asked for (no pure pass), the small supports first
// (NplayerOptions::small_supports), then the simplicial path.
void BM_NplayerSolverMixed(benchmark::State& st) {
  const GamePool gs(shape(st), pool_size(2000), 11);
  NplayerSolver solver;
  NplayerOptions opt;
  opt.mixed_only = true;
  opt.small_supports = true;
  run_pool(st, gs, "mixed", [&](const NormalFormGame<double>& g) {
    auto r = solver.solve(g, opt);
    return r.found ? r.strategies : StrategyProfile<double>{};
  });
}

// The mixed path without the small-support pass first, as StageSolver and `nashgrid solve
// --method simpdiv` run it: the simplicial path always runs.
void BM_NplayerSolverSimpdiv(benchmark::State& st) {
  const GamePool gs(shape(st), pool_size(2000), 11);
  NplayerSolver solver;
  NplayerOptions opt;
  opt.mixed_only = true;
  run_pool(st, gs, "simpdiv", [&](const NormalFormGame<double>& g) {
    auto r = solver.solve(g, opt);
    return r.found ? r.strategies : StrategyProfile<double>{};
  });
}

// The baseline: StageSolver's method before this solver (pure profiles checked one by one,
// then the support search for the first mixed equilibrium), on the first games of the pool.
void BM_BaselinePureThenSupportSearch(benchmark::State& st) {
  const GamePool gs(shape(st), std::min(pool_size(2000), static_cast<int>(st.range(2))), 11);
  run_pool(st, gs, "baseline", [&](const NormalFormGame<double>& g) {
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
BENCHMARK(BM_NplayerSolverSimpdiv)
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
