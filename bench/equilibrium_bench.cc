// Stage-game solver speed (issue 3). Each benchmark cycles through a fixed pool of random
// games drawn with a seeded Rng, so every run times the same games; lrsnash is timed in the
// same run on the same 6x6 games (as a subprocess, with its start-up measured separately on a
// 1x1 game) for the ratio reported in docs/performance.md.
#include <benchmark/benchmark.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>

#include "nashgrid/core/random.h"
#include "nashgrid/equilibrium/bimatrix.h"
#include "nashgrid/equilibrium/lemke_howson.h"
#include "nashgrid/equilibrium/lemke_howson_workspace.h"
#include "nashgrid/equilibrium/linear_programs.h"
#include "nashgrid/equilibrium/lrsnash_io.h"
#include "nashgrid/equilibrium/nplayer_pure.h"
#include "nashgrid/equilibrium/pure.h"
#include "nashgrid/equilibrium/stage_solver.h"
#include "nashgrid/equilibrium/vertex_enumeration.h"
#include "nashgrid/equilibrium/vertex_search.h"

namespace nashgrid {
namespace {

constexpr int kPool = 256;

std::vector<Bimatrix<double>> double_games(int n, std::uint64_t seed) {
  Rng rng(seed);
  std::vector<Bimatrix<double>> gs;
  for (int k = 0; k < kPool; ++k) {
    Bimatrix<double> g(n, n);
    for (auto* v : {&g.a, &g.b})
      for (double& x : *v) x = rng.uniform01();
    gs.push_back(std::move(g));
  }
  return gs;
}

// kind 0: integers 0..99; kind 1: decimals k / 10^6 in [-1, 1]; kind 2: full doubles.
std::vector<Bimatrix<Rational>> exact_games(int n, int kind, std::uint64_t seed) {
  Rng rng(seed);
  std::vector<Bimatrix<Rational>> gs;
  for (int k = 0; k < kPool; ++k) {
    Bimatrix<Rational> g(n, n);
    for (auto* v : {&g.a, &g.b})
      for (auto& q : *v) {
        if (kind == 0)
          q = static_cast<long>(rng.uniform_int(100));
        else if (kind == 1)
          q = Rational(static_cast<long>(rng.uniform_int(2000001)) - 1000000, 1000000);
        else
          q = rational_from_double(rng.uniform01());
        q.canonicalize();
      }
    gs.push_back(std::move(g));
  }
  return gs;
}

void BM_LemkeHowsonDouble(benchmark::State& st) {
  const int n = static_cast<int>(st.range(0));
  const auto gs = double_games(n, 1);
  LemkeHowsonWorkspace ws;
  std::vector<double> x(n), y(n);
  std::size_t k = 0;
  for (auto _ : st) {
    const auto& g = gs[k++ % kPool];
    benchmark::DoNotOptimize(ws.solve(g.a, g.b, n, n, 0, x, y));
    benchmark::DoNotOptimize(x.data());
  }
}
BENCHMARK(BM_LemkeHowsonDouble)->Arg(3)->Arg(6)->Arg(20)->Arg(50);

// What a learner calls: LH plus the regret check and expected values.
void BM_StageSolverFirst(benchmark::State& st) {
  const int n = static_cast<int>(st.range(0));
  const auto gs = double_games(n, 1);
  std::vector<std::vector<double>> layouts;
  for (const auto& g : gs) {
    std::vector<double> p;
    for (std::size_t k = 0; k < g.a.size(); ++k) p.insert(p.end(), {g.a[k], g.b[k]});
    layouts.push_back(std::move(p));
  }
  StageSolver solver(SelectionRule::parse("first:0"));
  std::vector<double> s(2 * n), v(2);
  const std::vector<int> actions{n, n};
  std::size_t k = 0;
  for (auto _ : st) {
    solver.solve(actions, layouts[k++ % kPool], s, v);
    benchmark::DoNotOptimize(s.data());
  }
}
BENCHMARK(BM_StageSolverFirst)->Arg(6);

void BM_AllExtremeEquilibriaExact(benchmark::State& st) {
  const auto gs = exact_games(static_cast<int>(st.range(0)), static_cast<int>(st.range(1)), 2);
  std::size_t k = 0, found = 0;
  for (auto _ : st) {
    const auto eqs = extreme_equilibria(gs[k++ % kPool]);
    found += eqs.size();
    benchmark::DoNotOptimize(eqs.data());
  }
  st.counters["equilibria_per_game"] = static_cast<double>(found) / static_cast<double>(st.iterations());
}
BENCHMARK(BM_AllExtremeEquilibriaExact)->Args({6, 0})->Args({6, 1})->Args({6, 2})->Args({8, 0});

// The two exact methods side by side (extreme_equilibria() picks by size, see
// kReverseSearchFromActions): breadth-first search storing every basis, and reverse search.
template <std::vector<Equilibrium<Rational>> (*Method)(const Bimatrix<Rational>&)>
void all_extreme(benchmark::State& st) {
  const auto gs = exact_games(static_cast<int>(st.range(0)), static_cast<int>(st.range(1)), 2);
  std::size_t k = 0;
  for (auto _ : st) {
    const auto eqs = Method(gs[k++ % kPool]);
    benchmark::DoNotOptimize(eqs.data());
  }
}
std::vector<Equilibrium<Rational>> reverse_search(const Bimatrix<Rational>& g) {
  return extreme_equilibria_reverse_search(g);
}
void BM_AllExtremeBreadthFirst(benchmark::State& st) { all_extreme<extreme_equilibria_breadth_first>(st); }
void BM_AllExtremeReverseSearch(benchmark::State& st) { all_extreme<reverse_search>(st); }
BENCHMARK(BM_AllExtremeBreadthFirst)->Args({6, 0})->Args({8, 0})->Args({10, 0})->Args({12, 0})->Args({8, 1});
BENCHMARK(BM_AllExtremeReverseSearch)->Args({6, 0})->Args({8, 0})->Args({10, 0})->Args({12, 0})->Args({8, 1});

void BM_AllExtremeEquilibriaDouble(benchmark::State& st) {
  const int n = static_cast<int>(st.range(0));
  const auto gs = double_games(n, 3);
  ExtremeEquilibriaWorkspace ws;
  std::size_t k = 0;
  for (auto _ : st) {
    const auto& g = gs[k++ % kPool];
    benchmark::DoNotOptimize(ws.solve(g.a, g.b, n, n));
  }
}
BENCHMARK(BM_AllExtremeEquilibriaDouble)->Arg(6)->Arg(8);

// Pure equilibria of an m x 2 game whose row payoffs rise with the row (issue 10, item 15b):
// the direct check of every deviation (pure_equilibrium_profiles, the definition) scans ~m/2
// rows per profile, quadratic; the one pass per player (PureEquilibriumMarks, what
// pure_equilibria and `solve --method pure` use) is linear. Exact payoffs, as solve reads them.
NormalFormGame<Rational> tall_rising_game(int m) {
  Rng rng(15);
  NormalFormGame<Rational> g({m, 2});
  for (int i = 0; i < m; ++i)
    for (int j = 0; j < 2; ++j) {
      const std::size_t k = g.profile_index(std::vector<int>{i, j});
      g.payoff(k, 0) = i;
      g.payoff(k, 1) = static_cast<long>(rng.uniform_int(1000));
    }
  return g;
}
void BM_PureDirectTall(benchmark::State& st) {
  const auto g = tall_rising_game(static_cast<int>(st.range(0)));
  for (auto _ : st) benchmark::DoNotOptimize(pure_equilibrium_profiles(g));
}
void BM_PureMarksTall(benchmark::State& st) {
  const auto g = tall_rising_game(static_cast<int>(st.range(0)));
  PureEquilibriumMarks marks;
  for (auto _ : st) benchmark::DoNotOptimize(marks.find(g).size());
}
BENCHMARK(BM_PureDirectTall)->Arg(1000)->Arg(4000)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_PureMarksTall)->Arg(1000)->Arg(4000)->Arg(100000)->Unit(benchmark::kMillisecond);

void BM_CorrelatedEquilibriumLp(benchmark::State& st) {
  const auto gs = double_games(static_cast<int>(st.range(0)), 4);
  std::vector<NormalFormGame<double>> nf;
  for (const auto& g : gs) nf.push_back(to_normal_form(g));
  std::size_t k = 0;
  for (auto _ : st) {
    auto d = correlated_equilibrium(nf[k++ % kPool], CeObjective::kUtilitarian);
    benchmark::DoNotOptimize(d.data());
  }
}
BENCHMARK(BM_CorrelatedEquilibriumLp)->Arg(6);

void BM_MinimaxLp(benchmark::State& st) {
  const auto gs = double_games(static_cast<int>(st.range(0)), 5);
  std::vector<NormalFormGame<double>> nf;
  for (const auto& g : gs) nf.push_back(to_normal_form(g));
  std::size_t k = 0;
  for (auto _ : st) {
    auto z = solve_zero_sum(nf[k++ % kPool]);
    benchmark::DoNotOptimize(z.value);
  }
}
BENCHMARK(BM_MinimaxLp)->Arg(6);

// lrsnash on the same 6x6 games as BM_AllExtremeEquilibriaExact (args {6, kind}); kind -1 is a
// 1x1 game, which measures the process start-up alone.
void BM_LrsnashProcess(benchmark::State& st) {
  const char* lrs = "/usr/bin/lrsnash";
  if (!std::filesystem::exists(lrs)) {
    st.SkipWithError("lrsnash not installed");
    return;
  }
  const int kind = static_cast<int>(st.range(1));
  const auto dir = std::filesystem::temp_directory_path() / "nashgrid_bench_lrs";
  std::filesystem::create_directories(dir);
  std::vector<std::string> files;
  const auto gs = kind < 0 ? exact_games(1, 0, 2) : exact_games(static_cast<int>(st.range(0)), kind, 2);
  for (int k = 0; k < 32; ++k) {
    files.push_back((dir / (std::to_string(k) + ".lrs")).string());
    std::ofstream(files.back()) << to_lrsnash_input(gs[k]);
  }
  std::size_t k = 0;
  for (auto _ : st) {
    const std::string cmd =
        std::string("exec ") + lrs + " " + files[k++ % files.size()] + " > /dev/null 2>&1";
    if (std::system(cmd.c_str()) != 0) st.SkipWithError("lrsnash failed");
  }
}
BENCHMARK(BM_LrsnashProcess)->Args({6, 0})->Args({6, 1})->Args({1, -1})->Unit(benchmark::kMicrosecond);

}  // namespace
}  // namespace nashgrid

BENCHMARK_MAIN();
