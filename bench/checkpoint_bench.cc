// The cost of checkpoints (issue 10, item 11): a paper-1 Nash-Q run of 500,000 steps with its
// metrics every 10,000 steps (as `train` records them by default), saved every N steps to a
// temporary folder the way `train --checkpoint-every N --out DIR` saves it
// (experiment/checkpoint_files.h), against the same run without saves (N = 0) and against
// the previous format, which rewrote the whole run (every episode record) at every save
// (`TrainingRun::checkpoint()`, written atomically). Same run, same machine, same process.
#include <benchmark/benchmark.h>
#include <unistd.h>

#include <filesystem>

#include "nashgrid/core/atomic_file.h"
#include "nashgrid/experiment/checkpoint_files.h"
#include "nashgrid/experiment/training.h"
#include "nashgrid/game/compile.h"
#include "nashgrid/scenario/loader.h"

namespace nashgrid {
namespace {

const StochasticGame& paper1() {
  static const StochasticGame g = compile(load_scenario("paper-1"));
  return g;
}

// mode 0: no saves; 1: CheckpointFiles (state + appended history); 2: the whole run each time.
void run(benchmark::State& st, int mode) {
  const std::int64_t every = st.range(0), steps = 500000;
  const auto dir =
      std::filesystem::temp_directory_path() / ("nashgrid-ckpt-bench-" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  std::size_t bytes = 0;
  for (auto _ : st) {
    TrainingConfig c;
    c.steps = steps;
    c.seed = 3;
    c.exploit_prob = 0.5;
    TrainingRun r(paper1(), c, nullptr);
    CheckpointFiles files(dir);
    while (!r.done()) {
      r.advance(mode == 0 ? steps : every);
      if (r.done() || mode == 0) continue;
      if (mode == 1) {
        files.save(r);
        bytes = std::filesystem::file_size(files.state_path()) +
                std::filesystem::file_size(dir / "checkpoint.history");
      } else {
        const std::string all = r.checkpoint();
        write_file_atomically(dir / "whole.ckpt", all);
        bytes = all.size();
      }
    }
    benchmark::DoNotOptimize(r.finish());
  }
  std::filesystem::remove_all(dir);
  st.SetItemsProcessed(st.iterations() * steps);
  st.counters["checkpoint_bytes"] = static_cast<double>(bytes);
}

void BM_TrainPaper1NoCheckpoints(benchmark::State& st) { run(st, 0); }
void BM_TrainPaper1Checkpoints(benchmark::State& st) { run(st, 1); }
void BM_TrainPaper1WholeRunCheckpoints(benchmark::State& st) { run(st, 2); }

BENCHMARK(BM_TrainPaper1NoCheckpoints)->Arg(0)->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(3);
BENCHMARK(BM_TrainPaper1Checkpoints)
    ->Arg(100000)
    ->Arg(10000)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->Iterations(3);
BENCHMARK(BM_TrainPaper1WholeRunCheckpoints)
    ->Arg(100000)
    ->Arg(10000)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->Iterations(1);

}  // namespace
}  // namespace nashgrid

BENCHMARK_MAIN();
