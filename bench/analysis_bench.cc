// Benchmarks of the analysis layer. BM_NashValueIterationSweep: one Gauss-Seidel sweep of Nash
// value iteration on two robots in an open 32x32 square map (1,047,552 joint states, ~15.7M
// joint actions); target under 10 s per sweep and 2 GiB. BM_ExactAnalysisOfBuiltin: what
// `nashgrid analyze NAME --all-states --exact` computes (solve, certify, every state's exact
// table and stage equilibria) for each built-in scenario; target well under a second.
// BM_ExactCertificateOpenGrid: the exact certificate alone on the open grids.
#include <benchmark/benchmark.h>

#include <fstream>
#include <memory>
#include <string>

#include "nashgrid/analysis/certificate.h"
#include "nashgrid/analysis/equilibrium_search.h"
#include "nashgrid/analysis/nash_value_iteration.h"
#include "nashgrid/analysis/stage_table.h"
#include "nashgrid/game/compile.h"
#include "nashgrid/scenario/loader.h"

namespace nashgrid {
namespace {

// Two robots on a w x w open grid, 4-neighbour moves (none off the map); robot 1 from the
// bottom-left corner to the top-right, robot 2 the other diagonal. Entering the same cell
// bounces both back with -1; reaching one's goal pays 100 and ends the game; discount 0.99.
StochasticGame square_grid_game(int w) {
  const int cells = w * w;
  std::vector<std::string> labels;
  for (int c = 0; c < cells; ++c) labels.push_back(std::to_string(c));
  StochasticGameBuilder b(2, {"N", "S", "E", "W"}, labels, Rational(99, 100));
  const int goal[2] = {cells - 1, w - 1};
  const int start[2] = {0, cells - w};
  auto id = [&](int c1, int c2) {
    return static_cast<StateId>(static_cast<std::int64_t>(c1) * (cells - 1) + (c2 < c1 ? c2 : c2 - 1));
  };
  auto moves = [&](int c) {
    std::vector<std::uint8_t> m;
    int x = c % w, y = c / w;
    if (y + 1 < w) m.push_back(0);
    if (y > 0) m.push_back(1);
    if (x + 1 < w) m.push_back(2);
    if (x > 0) m.push_back(3);
    return m;
  };
  auto step = [&](int c, std::uint8_t a) { return a == 0 ? c + w : a == 1 ? c - w : a == 2 ? c + 1 : c - 1; };
  std::vector<std::vector<std::uint8_t>> legal(cells);
  for (int c = 0; c < cells; ++c) legal[c] = moves(c);
  for (int c1 = 0; c1 < cells; ++c1)
    for (int c2 = 0; c2 < cells; ++c2) {
      if (c1 == c2) continue;
      int pos[2] = {c1, c2};
      bool term = c1 == goal[0] || c2 == goal[1];
      b.add_state(pos, term, {legal[c1], legal[c2]});
    }
  b.set_start(id(start[0], start[1]));
  const std::vector<Rational> r00{0, 0}, r10{100, 0}, r01{0, 100}, r11{100, 100}, rc{-1, -1};
  for (int c1 = 0; c1 < cells; ++c1)
    for (int c2 = 0; c2 < cells; ++c2) {
      if (c1 == c2 || c1 == goal[0] || c2 == goal[1]) continue;
      int j = 0;
      for (auto a1 : legal[c1])
        for (auto a2 : legal[c2]) {
          int n1 = step(c1, a1), n2 = step(c2, a2);
          if (n1 == n2) {
            b.add_outcome(id(c1, c2), j++, id(c1, c2), 1, rc);
          } else {
            bool g1 = n1 == goal[0], g2 = n2 == goal[1];
            b.add_outcome(id(c1, c2), j++, id(n1, n2), 1, g1 ? (g2 ? r11 : r10) : (g2 ? r01 : r00));
          }
        }
    }
  return b.build();
}

double peak_rss_mib() {
  std::ifstream f("/proc/self/status");
  std::string line;
  while (std::getline(f, line))
    if (line.rfind("VmHWM:", 0) == 0) return std::stod(line.substr(6)) / 1024.0;
  return 0;
}

void BM_NashValueIterationSweep(benchmark::State& state) {
  const int w = static_cast<int>(state.range(0));
  static std::map<int, std::unique_ptr<StochasticGame>> games;
  auto& g = games[w];
  if (!g) g = std::make_unique<StochasticGame>(square_grid_game(w));
  const int n = g->num_players();
  std::vector<double> q(g->total_joint_actions() * n, 0.0),
      values(static_cast<std::size_t>(g->num_states()) * n, 0.0);
  StationaryPolicy policy(*g);
  StageSolver solver;
  double change = 0;
  for (auto _ : state) {
    change = nash_value_iteration_sweep(*g, solver, q, values, policy);
    benchmark::DoNotOptimize(change);
  }
  std::size_t policy_bytes = 0;
  for (StateId s = 0; s < g->num_states(); ++s)
    policy_bytes += policy.state_strategies(s).size() * sizeof(double);
  state.counters["states"] = g->num_states();
  state.counters["joint_actions"] = static_cast<double>(g->total_joint_actions());
  state.counters["game_MiB"] = static_cast<double>(g->memory_bytes()) / (1 << 20);
  state.counters["solver_tables_MiB"] =
      static_cast<double>((q.size() + values.size()) * sizeof(double) + policy_bytes) / (1 << 20);
  state.counters["peak_rss_MiB"] = peak_rss_mib();
  state.counters["last_change"] = change;
}
BENCHMARK(BM_NashValueIterationSweep)->Arg(8)->Arg(32)->Unit(benchmark::kMillisecond)->Iterations(3);

// Nash value iteration run to its fixed point (largest relative value change below 1e-13) on
// the same maps: the whole solve, once; counters give the sweeps taken and the final change.
void BM_NashValueIterationToConvergence(benchmark::State& state) {
  const int w = static_cast<int>(state.range(0));
  const StochasticGame g = square_grid_game(w);
  NashValueIterationOptions options;
  options.max_iterations = 100000;
  int sweeps = 0;
  double residual = 0;
  bool converged = false;
  for (auto _ : state) {
    const auto r = nash_value_iteration(g, options);
    sweeps = r.iterations;
    residual = r.residual;
    converged = r.converged;
    benchmark::DoNotOptimize(r.values.data());
  }
  state.counters["sweeps"] = sweeps;
  state.counters["residual"] = residual;
  state.counters["converged"] = converged ? 1 : 0;
  state.counters["peak_rss_MiB"] = peak_rss_mib();
}
BENCHMARK(BM_NashValueIterationToConvergence)
    ->Arg(8)
    ->Arg(16)
    ->Arg(32)
    ->Unit(benchmark::kSecond)
    ->Iterations(1);

// The exact certificate alone (rationalize the profile, evaluate it exactly, check every
// one-shot deviation) of the level-ordered fixed point on the same maps: issue 9's dominant
// cost on big rooms. Counter: certified exactly (1) or not.
void BM_ExactCertificateOpenGrid(benchmark::State& state) {
  const int w = static_cast<int>(state.range(0));
  const StochasticGame g = square_grid_game(w);
  NashValueIterationOptions options;
  options.order = NashValueIterationOptions::Order::kLevels;
  options.keep_q = false;
  const auto r = nash_value_iteration(g, options);
  bool exact = false;
  for (auto _ : state) {
    Certificate c = certify(g, r.policy);
    exact = c.status == Certificate::Status::kExact;
    benchmark::DoNotOptimize(c.values.num_distinct());
  }
  state.counters["exact"] = exact ? 1 : 0;
  state.counters["peak_rss_MiB"] = peak_rss_mib();
}
BENCHMARK(BM_ExactCertificateOpenGrid)->Arg(12)->Arg(32)->Unit(benchmark::kSecond)->Iterations(1);

void BM_ExactAnalysisOfBuiltin(benchmark::State& state, const char* name) {
  for (auto _ : state) {
    StochasticGame g = compile(load_scenario(name));
    auto r = nash_value_iteration(g, {});
    Certificate c = certify(g, r.policy);
    std::size_t eqs = 0;
    for (StateId s = 0; s < g.num_states(); ++s)
      if (!g.is_terminal(s)) eqs += stage_table(g, c, s).equilibria.size();
    benchmark::DoNotOptimize(eqs);
    if (c.status != Certificate::Status::kExact) state.SkipWithError("not certified exactly");
  }
}
BENCHMARK_CAPTURE(BM_ExactAnalysisOfBuiltin, paper1, "paper-1")->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_ExactAnalysisOfBuiltin, paper2, "paper-2")->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_ExactAnalysisOfBuiltin, gg1, "hu-wellman-gg1")->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_ExactAnalysisOfBuiltin, gg2, "hu-wellman-gg2")->Unit(benchmark::kMillisecond);

// The default rule's fallback (issue 9): on a room where first:0 reaches no fixed point, the
// time until a certified rule is found (analyze_rule as the command runs it, no search).
// Counters: rules tried after first:0, sweeps of first:0 before it was stopped.
void BM_DefaultRuleFallback(benchmark::State& state, const char* file) {
  StochasticGame g =
      compile(load_scenario(std::string(NASHGRID_SOURCE_DIR) + "/tests/data/scenarios/" + file));
  AnalyzedRuleOptions ao;
  ao.fallback = true;
  for (auto _ : state) {
    AnalyzedRule ar = analyze_rule(g, SelectionRule{}, {}, ao);
    if (ar.analyzed == 0) state.SkipWithError("no rule certified");
    state.counters["tried"] = static_cast<double>(ar.tried.size());
    state.counters["first0_sweeps"] = ar.runs.front().vi.iterations;
  }
}
BENCHMARK_CAPTURE(BM_DefaultRuleFallback, room5x5, "room-5x5.yaml")->Unit(benchmark::kMillisecond);
// Stopped as stalled after two blocks of 459 sweeps (the budget is 6,958).
BENCHMARK_CAPTURE(BM_DefaultRuleFallback, stalled, "soak-stall.yaml")
    ->Unit(benchmark::kMillisecond)
    ->Iterations(2);

}  // namespace
}  // namespace nashgrid

BENCHMARK_MAIN();
