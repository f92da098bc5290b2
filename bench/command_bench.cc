// The nashgrid command end to end, as a user runs it (one process per iteration, wall time):
// start-up on small inputs, `solve` on one game and on a folder of 1,000 games against
// lrsnash on each of the same games, and the training runs of issue 16's table. The in-process
// kernels these compare with are in equilibrium_bench and learning_bench; for the training
// runs, the same steps played in this process (no metrics, no result files) sit beside the
// command here, so the ratio of the two comes from one run of this program.
// Each command row also reports `child_cpu_ms`, the CPU time (user + system) of the nashgrid
// process per iteration (getrusage of the children), which a loaded machine inflates less
// than wall time. NASHGRID_BENCH_BINARY=PATH runs another nashgrid binary (a previous build)
// in place of this build's, for before / after figures from one run.
#include <benchmark/benchmark.h>
#include <sys/resource.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>

#include "nashgrid/core/random.h"
#include "nashgrid/equilibrium/bimatrix.h"
#include "nashgrid/equilibrium/lrsnash_io.h"
#include "nashgrid/experiment/batch.h"
#include "nashgrid/experiment/training.h"
#include "nashgrid/game/compile.h"
#include "nashgrid/scenario/loader.h"

namespace nashgrid {
namespace {

namespace fs = std::filesystem;

const fs::path& workdir() {
  static const fs::path dir = [] {
    const auto d = fs::temp_directory_path() / ("nashgrid_command_bench_" + std::to_string(::getpid()));
    fs::create_directories(d);
    return d;
  }();
  return dir;
}

// Integer payoffs 0..99, as in equilibrium_bench's exact games.
Bimatrix<long> random_game(Rng& rng, int n) {
  Bimatrix<long> g(n, n);
  for (auto* v : {&g.a, &g.b})
    for (long& x : *v) x = static_cast<long>(rng.uniform_int(100));
  return g;
}

std::string nfg(const Bimatrix<long>& g) {
  std::string s =
      "NFG 1 R \"bench\" { \"1\" \"2\" } { " + std::to_string(g.rows) + " " + std::to_string(g.cols) + " }\n";
  for (int j = 0; j < g.cols; ++j)
    for (int i = 0; i < g.rows; ++i) s += std::to_string(g.A(i, j)) + " " + std::to_string(g.B(i, j)) + " ";
  return s + "\n";
}

std::string lrs(const Bimatrix<long>& g) {
  Bimatrix<Rational> q(g.rows, g.cols);
  for (std::size_t k = 0; k < g.a.size(); ++k) {
    q.a[k] = g.a[k];
    q.b[k] = g.b[k];
  }
  return to_lrsnash_input(q);
}

// `count` games of size n in a folder of their own, as .nfg and .lrs files.
fs::path game_folder(int n, int count) {
  const auto dir = workdir() / ("games_" + std::to_string(n) + "_" + std::to_string(count));
  if (fs::exists(dir)) return dir;
  fs::create_directories(dir / "nfg");
  fs::create_directories(dir / "lrs");
  Rng rng(20261216 + n);
  for (int k = 0; k < count; ++k) {
    const auto g = random_game(rng, n);
    char name[16];
    std::snprintf(name, sizeof name, "%05d", k);
    std::ofstream(dir / "nfg" / (std::string(name) + ".nfg")) << nfg(g);
    std::ofstream(dir / "lrs" / (std::string(name) + ".lrs")) << lrs(g);
  }
  return dir;
}

double children_cpu_seconds() {
  rusage u{};
  ::getrusage(RUSAGE_CHILDREN, &u);
  return static_cast<double>(u.ru_utime.tv_sec + u.ru_stime.tv_sec) +
         1e-6 * static_cast<double>(u.ru_utime.tv_usec + u.ru_stime.tv_usec);
}

std::string binary() {
  const char* other = std::getenv("NASHGRID_BENCH_BINARY");
  return other != nullptr && *other != '\0' ? other : NASHGRID_BINARY;
}

// Runs a shell command per iteration; child_cpu_ms is its CPU time (user + system).
void run_process(benchmark::State& st, const std::string& cmd) {
  const double cpu0 = children_cpu_seconds();
  for (auto _ : st)
    if (std::system(cmd.c_str()) != 0) st.SkipWithError(("failed: " + cmd).c_str());
  st.counters["child_cpu_ms"] = 1e3 * (children_cpu_seconds() - cpu0) / static_cast<double>(st.iterations());
}

void run(benchmark::State& st, const std::string& args) {
  run_process(st, "exec " + binary() + " " + args + " > /dev/null 2>&1");
}

void BM_SolveStartUp2x2(benchmark::State& st) {
  run(st, "solve " + (game_folder(2, 1) / "nfg" / "00000.nfg").string() + " --method all");
}
void BM_Solve6x6All(benchmark::State& st) {
  run(st, "solve " + (game_folder(6, 1) / "nfg" / "00000.nfg").string() + " --method all");
}
void BM_ShowBuiltin(benchmark::State& st) { run(st, "show paper-1"); }
void BM_ValidateFile(benchmark::State& st) {
  run(st, std::string("validate ") + NASHGRID_SOURCE_DIR "/scenarios/paper-1.yaml");
}
void BM_Version(benchmark::State& st) { run(st, "--version"); }

// 1,000 6x6 games: one nashgrid process for the folder, against one lrsnash process per game.
void BM_SolveFolder1000Games6x6(benchmark::State& st) {
  run(st, "solve " + (game_folder(6, 1000) / "nfg").string() + " --method all");
}
void BM_LrsnashPerGame1000Games6x6(benchmark::State& st) {
  const auto dir = game_folder(6, 1000) / "lrs";
  const std::string cmd =
      "cd '" + dir.string() + "' && for f in *.lrs; do /usr/bin/lrsnash \"$f\" > /dev/null 2>&1; done";
  if (!fs::exists("/usr/bin/lrsnash")) {
    st.SkipWithError("lrsnash not installed");
    return;
  }
  for (auto _ : st)
    if (std::system(cmd.c_str()) != 0) st.SkipWithError("lrsnash failed");
}

// Issue 16 item 4: every extreme equilibrium of one random 20x20 game (payoffs 0..99), the
// command against lrsnash, each a process; minutes each (run them with
// --benchmark_filter=20x20). child_cpu_ms is the process's CPU time.
void BM_SolveAll20x20(benchmark::State& st) {
  run(st, "solve " + (game_folder(20, 1) / "nfg" / "00000.nfg").string() + " --method all --exact");
}
void BM_LrsnashAll20x20(benchmark::State& st) {
  if (!fs::exists("/usr/bin/lrsnash")) {
    st.SkipWithError("lrsnash not installed");
    return;
  }
  run_process(st, "exec /usr/bin/lrsnash '" + (game_folder(20, 1) / "lrs" / "00000.lrs").string() +
                      "' > /dev/null 2>&1");
}

void BM_TrainNashQPaper1(benchmark::State& st) {
  run(st, "train paper-1 --algo nashq --steps 2000000 --out " + (workdir() / "nashq").string());
  st.counters["steps_per_s"] =
      benchmark::Counter(2e6 * static_cast<double>(st.iterations()), benchmark::Counter::kIsRate);
}
void BM_TrainCeqUPaper1(benchmark::State& st) {
  run(st, "train paper-1 --algo ceq-u --steps 200000 --out " + (workdir() / "ceq").string());
  st.counters["steps_per_s"] =
      benchmark::Counter(2e5 * static_cast<double>(st.iterations()), benchmark::Counter::kIsRate);
}

// The steps of the two training commands above, in this process: the same scenario,
// algorithm, number of steps, exploration and learning rate, from scratch, one thread, but
// without the exact reference, the metrics every steps/200 steps, the final NashConv and the
// result files.
void in_process_steps(benchmark::State& st, Algorithm algo, std::int64_t steps) {
  static const StochasticGame g = compile(load_scenario("paper-1"));
  TrainingConfig c;
  c.learner.algorithm = algo;
  c.learner.alpha = LearningRate::parse("visits");
  c.steps = steps;
  c.exploit_prob = 0.5;
  c.seed = run_seed(0, 0);  // the command's, at its default --seed 0
  c.metrics_every = std::int64_t{1} << 62;
  c.keep_tables = false;
  for (auto _ : st) {
    TrainingRun r(g, c, nullptr);
    benchmark::DoNotOptimize(r.advance(steps));
  }
  st.counters["steps_per_s"] = benchmark::Counter(
      static_cast<double>(steps) * static_cast<double>(st.iterations()), benchmark::Counter::kIsRate);
}
void BM_TrainNashQPaper1InProcess(benchmark::State& st) { in_process_steps(st, Algorithm::kNashQ, 2000000); }
void BM_TrainCeqUPaper1InProcess(benchmark::State& st) {
  in_process_steps(st, Algorithm::kCeqUtilitarian, 200000);
}

BENCHMARK(BM_Version)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_SolveStartUp2x2)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_Solve6x6All)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_ShowBuiltin)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_ValidateFile)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_SolveFolder1000Games6x6)->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(3);
BENCHMARK(BM_LrsnashPerGame1000Games6x6)->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(1);
BENCHMARK(BM_SolveAll20x20)->Unit(benchmark::kSecond)->UseRealTime()->Iterations(1);
BENCHMARK(BM_LrsnashAll20x20)->Unit(benchmark::kSecond)->UseRealTime()->Iterations(1);
BENCHMARK(BM_TrainNashQPaper1)->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(3);
BENCHMARK(BM_TrainNashQPaper1InProcess)->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(3);
BENCHMARK(BM_TrainCeqUPaper1)->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(3);
BENCHMARK(BM_TrainCeqUPaper1InProcess)->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(3);

}  // namespace
}  // namespace nashgrid

BENCHMARK_MAIN();
