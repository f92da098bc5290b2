// Learning speed: environment steps per second of one training run, single thread, stage-game
// solves included (the target: Nash-Q >= 2M steps/s on paper-1, paper-2 and
// hu-wellman-gg1; the other algorithms within 3x, CE-Q's linear programs stated apart).
// Each benchmark plays 2^16 steps of a run that started from scratch at exploit-prob 0.5,
// so the steady state mixes exploring and exploiting steps as the paper's runs do.
#include <benchmark/benchmark.h>

#include <map>
#include <memory>

#include "nashgrid/experiment/training.h"
#include "nashgrid/game/compile.h"
#include "nashgrid/scenario/loader.h"

namespace nashgrid {
namespace {

const StochasticGame& game(const std::string& name) {
  static std::map<std::string, std::unique_ptr<StochasticGame>> cache;
  auto& g = cache[name];
  if (!g) g = std::make_unique<StochasticGame>(compile(load_scenario(name)));
  return *g;
}

void run(benchmark::State& state, const std::string& scenario, Algorithm algo, const char* alpha) {
  const StochasticGame& g = game(scenario);
  TrainingConfig c;
  c.learner.algorithm = algo;
  c.learner.alpha = LearningRate::parse(alpha);
  c.steps = std::int64_t{1} << 62;
  c.exploit_prob = 0.5;
  c.seed = 1;
  c.metrics_every = std::int64_t{1} << 62;  // metrics are not what is measured here
  c.keep_tables = false;
  TrainingRun r(g, c, nullptr);
  r.advance(1 << 14);  // warm-up: tables touched, workspaces allocated
  constexpr std::int64_t kSteps = 1 << 16;
  for (auto _ : state) benchmark::DoNotOptimize(r.advance(kSteps));
  state.SetItemsProcessed(state.iterations() * kSteps);
}

#define NASHGRID_LEARNING_BENCH(NAME, SCENARIO, ALGO, ALPHA)        \
  void NAME(benchmark::State& s) { run(s, SCENARIO, ALGO, ALPHA); } \
  BENCHMARK(NAME)->Unit(benchmark::kMillisecond)

NASHGRID_LEARNING_BENCH(NashQ_Paper1, "paper-1", Algorithm::kNashQ, "visits");
NASHGRID_LEARNING_BENCH(NashQ_Paper2, "paper-2", Algorithm::kNashQ, "visits");
NASHGRID_LEARNING_BENCH(NashQ_HuWellmanGG1, "hu-wellman-gg1", Algorithm::kNashQ, "visits");
NASHGRID_LEARNING_BENCH(NashQ_Paper1_Constant, "paper-1", Algorithm::kNashQ, "constant:0.5");
NASHGRID_LEARNING_BENCH(IndependentQ_Paper1, "paper-1", Algorithm::kIndependentQ, "visits");
NASHGRID_LEARNING_BENCH(FriendQ_Paper1, "paper-1", Algorithm::kFriendQ, "visits");
NASHGRID_LEARNING_BENCH(FoeQ_Paper1, "paper-1", Algorithm::kFoeQ, "visits");
NASHGRID_LEARNING_BENCH(CeqU_Paper1, "paper-1", Algorithm::kCeqUtilitarian, "visits");
NASHGRID_LEARNING_BENCH(CeqL_Paper1, "paper-1", Algorithm::kCeqLibertarian, "visits");
NASHGRID_LEARNING_BENCH(WolfPhc_Paper1, "paper-1", Algorithm::kWolfPhc, "visits");
NASHGRID_LEARNING_BENCH(IndependentQ_Paper2, "paper-2", Algorithm::kIndependentQ, "visits");
NASHGRID_LEARNING_BENCH(FriendQ_Paper2, "paper-2", Algorithm::kFriendQ, "visits");
NASHGRID_LEARNING_BENCH(WolfPhc_Paper2, "paper-2", Algorithm::kWolfPhc, "visits");
// Three robots (issue 11's target: Nash-Q >= 1M steps/s on drones-3), and the others there.
NASHGRID_LEARNING_BENCH(NashQ_Drones3, "drones-3", Algorithm::kNashQ, "visits");
NASHGRID_LEARNING_BENCH(NashQ_Passage3, "passage-3", Algorithm::kNashQ, "visits");
NASHGRID_LEARNING_BENCH(IndependentQ_Drones3, "drones-3", Algorithm::kIndependentQ, "visits");
NASHGRID_LEARNING_BENCH(FriendQ_Drones3, "drones-3", Algorithm::kFriendQ, "visits");
NASHGRID_LEARNING_BENCH(FoeQ_Drones3, "drones-3", Algorithm::kFoeQ, "visits");
NASHGRID_LEARNING_BENCH(CeqU_Drones3, "drones-3", Algorithm::kCeqUtilitarian, "visits");
NASHGRID_LEARNING_BENCH(WolfPhc_Drones3, "drones-3", Algorithm::kWolfPhc, "visits");

}  // namespace
}  // namespace nashgrid

BENCHMARK_MAIN();
