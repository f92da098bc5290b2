// Benchmarks of loading and compiling scenarios. BM_LoadAndCompileBuiltin: YAML to game for
// each built-in (what every command pays before it starts; target well under 10 ms).
// BM_CompileSquare: compile() on open square maps with 2 robots (w x w, w = 8, 16, 32) and 3
// robots (6 x 6), reporting states and joint actions per second.
#include <benchmark/benchmark.h>

#include <string>

#include "nashgrid/game/compile.h"
#include "nashgrid/scenario/builtin.h"
#include "nashgrid/scenario/loader.h"

namespace nashgrid {
namespace {

// An open w x w square map; robots start along the bottom row and aim for the top row.
std::string square_yaml(int w, int robots) {
  std::string y = "topology:\n  type: square\n  map: |\n";
  for (int r = 0; r < w; ++r) {
    y += "   ";
    for (int c = 0; c < w; ++c) y += " c" + std::to_string(r * w + c);
    y += "\n";
  }
  y += "robots:\n";
  for (int i = 0; i < robots; ++i) {
    int start = (w - 1) * w + i * (w - 1) / std::max(1, robots - 1);
    int goal = w - 1 - i * (w - 1) / std::max(1, robots - 1);
    y += "  - {start: c" + std::to_string(start) + ", goals: c" + std::to_string(goal) + "}\n";
  }
  return y;
}

void BM_LoadAndCompileBuiltin(benchmark::State& state) {
  const std::string name = builtin_scenario_names()[static_cast<std::size_t>(state.range(0))];
  state.SetLabel(name);
  for (auto _ : state) {
    StochasticGame g = compile(load_scenario(name));
    benchmark::DoNotOptimize(g.num_states());
  }
}
BENCHMARK(BM_LoadAndCompileBuiltin)->DenseRange(0, 3)->Unit(benchmark::kMicrosecond);

void BM_CompileSquare(benchmark::State& state) {
  const int w = static_cast<int>(state.range(0)), robots = static_cast<int>(state.range(1));
  Scenario s = load_scenario_text(square_yaml(w, robots), "square.yaml");
  std::int64_t states = 0, joints = 0;
  for (auto _ : state) {
    StochasticGame g = compile(s);
    states = g.num_states();
    joints = static_cast<std::int64_t>(g.total_joint_actions());
  }
  state.counters["states"] = static_cast<double>(states);
  state.counters["joint_actions"] = static_cast<double>(joints);
  state.counters["joint_actions_per_s"] =
      benchmark::Counter(static_cast<double>(joints), benchmark::Counter::kIsIterationInvariantRate);
}
BENCHMARK(BM_CompileSquare)
    ->Args({8, 2})
    ->Args({16, 2})
    ->Args({32, 2})
    ->Args({6, 3})
    ->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace nashgrid

BENCHMARK_MAIN();
