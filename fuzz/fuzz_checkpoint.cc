// libFuzzer target: reading a training checkpoint (TrainingRun::restore, learning/state_io.h)
// on any bytes, for runs of three algorithms on paper-1. A bad file must end in an InputError;
// anything else (another exception, a crash, a leak, a hang, an allocation beyond libFuzzer's
// -rss_limit_mb) is a finding. A checkpoint that restores is played on for a few steps and
// saved again. With NASHGRID_FUZZ_WRITE_SEEDS=DIR the target writes one valid checkpoint per
// algorithm into DIR and exits (the seed corpus: without it no input gets past the identity).
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <fstream>
#include <memory>
#include <string>
#include <vector>

#include "nashgrid/core/error.h"
#include "nashgrid/experiment/training.h"
#include "nashgrid/game/compile.h"
#include "nashgrid/scenario/loader.h"

namespace {

const nashgrid::StochasticGame& game() {
  static const nashgrid::StochasticGame g = nashgrid::compile(nashgrid::load_scenario("paper-1"));
  return g;
}

std::vector<nashgrid::TrainingConfig> configs() {
  std::vector<nashgrid::TrainingConfig> out;
  for (auto a :
       {nashgrid::Algorithm::kNashQ, nashgrid::Algorithm::kIndependentQ, nashgrid::Algorithm::kWolfPhc}) {
    nashgrid::TrainingConfig c;
    c.learner.algorithm = a;
    c.steps = 3000;
    c.metrics_every = 200;
    c.max_episode_steps = 40;
    c.keep_tables = false;
    out.push_back(c);
  }
  return out;
}

}  // namespace

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  if (const char* dir = std::getenv("NASHGRID_FUZZ_WRITE_SEEDS")) {
    int k = 0;
    for (const auto& c : configs()) {
      nashgrid::TrainingRun run(game(), c);
      run.advance(700 + 300 * k);
      std::ofstream(std::string(dir) + "/checkpoint-" + std::to_string(k++) + ".ckpt", std::ios::binary)
          << run.checkpoint();
    }
    std::exit(0);
  }
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const std::vector<nashgrid::TrainingConfig> all = configs();
  const std::string text(reinterpret_cast<const char*>(data), size);
  for (const auto& c : all) {
    nashgrid::TrainingRun run(game(), c);
    try {
      run.restore(text, "fuzz.ckpt");
    } catch (const nashgrid::InputError&) {
      continue;
    }
    run.advance(50);
    (void)run.checkpoint();
  }
  return 0;
}
