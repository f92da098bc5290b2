// The cost of checkpoints (issue 10, item 11): a paper-1 Nash-Q run of 500,000 steps with its
// metrics every 10,000 steps (as `train` records them by default), saved every N steps to a
// temporary folder the way `train --checkpoint-every N --out DIR` saves it
// (experiment/checkpoint_files.h), against the same run without saves (N = 0) and against
// the previous format, which rewrote the whole run (every episode record) at every save
// (`TrainingRun::checkpoint()`, written atomically). Same run, same machine, same process.
// BM_TrainCommandPaper1/N runs the real command, `nashgrid train paper-1 --algo nashq --steps
// 2000000 --out DIR --checkpoint-every N` (N = 0: without checkpoints), one process per
// iteration, wall time; `vs_no_checkpoints` is its time over that of N = 0 in the same run of
// this program, `child_cpu_ms` the CPU time of the process. NASHGRID_BENCH_BINARY=PATH runs
// another nashgrid binary (a previous build) in place of this build's.
#include <benchmark/benchmark.h>
#include <sys/resource.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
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

// mode 0: no saves; 1: CheckpointFiles (state + appended history, flushed in the background
// as `train` does); 2: the whole run each time (written and flushed before the run goes on).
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
        files.save_in_background(r);
      } else {
        const std::string all = r.checkpoint();
        write_file_atomically(dir / "whole.ckpt", all);
        bytes = all.size();
      }
    }
    if (mode == 1) {
      files.wait();
      bytes = std::filesystem::file_size(files.state_path()) +
              std::filesystem::file_size(dir / "checkpoint.history");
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

std::string binary() {
  const char* other = std::getenv("NASHGRID_BENCH_BINARY");
  return other != nullptr ? other : NASHGRID_BINARY;
}

double children_cpu_seconds() {
  rusage u{};
  ::getrusage(RUSAGE_CHILDREN, &u);
  return static_cast<double>(u.ru_utime.tv_sec + u.ru_stime.tv_sec) +
         1e-6 * static_cast<double>(u.ru_utime.tv_usec + u.ru_stime.tv_usec);
}

void BM_TrainCommandPaper1(benchmark::State& st) {
  static double no_checkpoints_seconds = 0;  // the row N = 0 of this run
  const std::int64_t every = st.range(0);
  const auto dir =
      std::filesystem::temp_directory_path() / ("nashgrid-ckpt-command-" + std::to_string(::getpid()));
  const std::string cmd = "exec " + binary() + " train paper-1 --algo nashq --steps 2000000 --quiet --out " +
                          dir.string() + (every > 0 ? " --checkpoint-every " + std::to_string(every) : "") +
                          " > /dev/null 2>&1";
  const double cpu0 = children_cpu_seconds();
  double seconds = 0;
  for (auto _ : st) {
    st.PauseTiming();
    std::filesystem::remove_all(dir);
    st.ResumeTiming();
    const auto t0 = std::chrono::steady_clock::now();
    if (std::system(cmd.c_str()) != 0) st.SkipWithError(("failed: " + cmd).c_str());
    seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  }
  std::filesystem::remove_all(dir);
  const double per_run = seconds / static_cast<double>(st.iterations());
  if (every == 0) no_checkpoints_seconds = per_run;
  if (no_checkpoints_seconds > 0) st.counters["vs_no_checkpoints"] = per_run / no_checkpoints_seconds;
  st.counters["child_cpu_ms"] = 1e3 * (children_cpu_seconds() - cpu0) / static_cast<double>(st.iterations());
}

BENCHMARK(BM_TrainCommandPaper1)
    ->Arg(0)
    ->Arg(100000)
    ->Arg(10000)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->Iterations(5);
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
