// The options shared by `train` and `experiment`: the algorithm and its learning rate, the
// exploration probability (the paper's epsilon = probability of *exploiting*), run length,
// seeds and the metric interval. Parsed into an experiment::TrainingConfig.
#pragma once

#include <CLI/CLI.hpp>
#include <string>
#include <vector>

#include "nashgrid/experiment/training.h"

namespace nashgrid::cli {

struct LearningArgs {
  std::string algo = "nashq";
  std::string steps, episodes;  // numbers, "1e6" allowed
  std::string alpha = "visits";
  std::string selection = "first";
  double q_init = 0;
  std::int64_t max_episode_steps = 10000;
  std::string metrics_every;  // default: steps / 200, at least 1
  double wolf_delta_win = 0.01, wolf_delta_lose = 0.04;
  std::uint64_t seed = 0;
  double eq_tol = 1e-2;
  bool quiet = false;
};

// `with_exploit_prob`: whether --exploit-prob is a single value here (train) or parsed by
// the caller (experiment lists). `default_steps` is used when neither --steps nor --episodes
// is given.
void add_learning_args(CLI::App* cmd, LearningArgs& args, const std::string& default_steps);
TrainingConfig training_config(const LearningArgs& args, const std::string& default_steps);

// "0,0.25,1" -> {0, 0.25, 1}; throws InputError naming `field`.
std::vector<double> parse_number_list(const std::string& text, const std::string& field);
// "1e6", "250000" -> 1000000, 250000; throws InputError naming `field`.
std::int64_t parse_count(const std::string& text, const std::string& field);

extern const char* const kExploitProbHelp;

}  // namespace nashgrid::cli
