// The paper's experiments (Sec. VI) and the comparison its conclusion asks for, as plain
// functions over a compiled game: each runs its training runs (settings x seeds) in parallel,
// summarises them and returns the numbers together with tidy CSV texts. Drawing is left to
// report/ (the CLI renders the figures).
//   path length  (Fig. 7): mean path length per exploration setting with a 95% interval
//                 over seeds, and the length histogram with its (shifted) geometric fit;
//   q-average    (Fig. 8): the average Q (see CheckpointRecord) against steps, mean and 95%
//                 band over seeds, one curve per exploration setting;
//   convergence: the share of seeds whose final NashConv is within a stated tolerance (the
//                 headline: it holds whichever equilibrium a run reaches), with a Wilson
//                 interval; the NashConv mean with a bootstrap interval (it cannot be
//                 negative); and the share whose start-state policy is the selected
//                 equilibrium of the exact analysis, or any equilibrium it finds;
//   compare:      all of the above metrics for several algorithms side by side.
#pragma once

#include <map>
#include <string>
#include <vector>

#include "nashgrid/experiment/batch.h"
#include "nashgrid/experiment/statistics.h"
#include "nashgrid/experiment/training.h"

namespace nashgrid {

struct ExperimentSettings {
  TrainingConfig base;  // algorithm, steps or episodes, cap, metrics interval, ...
  int seeds = 20;       // runs per setting; run k has seed run_seed(seed, k)
  std::uint64_t seed = 0;
  int jobs = 1;  // worker threads (results do not depend on it)
  bool show_progress = false;
  double relative_tolerance = 1e-2;  // of the equilibrium match (ExactReference)
  // A run has converged when the NashConv of its learned stationary profile is at most this
  // (what all robots together gain by best responses; 0 for an exact equilibrium). It does not
  // depend on which of the game's equilibria the run reached.
  double nash_conv_tolerance = 0.5;
};

// ---- Fig. 7 ----
struct PathLengthConfig : ExperimentSettings {
  std::vector<double> exploit_probs{0, 0.25, 0.5, 0.75, 1};
};
struct PathLengthSetting {
  double exploit_prob = 0;
  std::vector<double> run_means;  // per seed: mean length of its completed episodes
  MeanInterval mean;              // over the seeds' means (t interval)
  std::int64_t episodes = 0, truncated = 0;
  double pooled_mean = 0;  // over all completed episodes of all seeds
  // The geometric fit on {shift, shift + 1, ...}, shift = the shortest observed length (no
  // path can be shorter than the distance to a goal): P(L = k) = (1 - p)^(k - shift) p, with
  // the maximum-likelihood p = 1 / (pooled_mean - shift + 1).
  std::int64_t geometric_shift = 1;
  double geometric_p = 0;
  std::map<std::int64_t, std::int64_t> histogram;  // completed episodes by length
};
struct PathLengthResult {
  std::vector<PathLengthSetting> settings;
  std::string runs_csv, summary_csv, histogram_csv;
};
PathLengthResult run_path_length_experiment(const StochasticGame& game, const PathLengthConfig& config);

// ---- Fig. 8 ----
struct QAverageConfig : ExperimentSettings {
  std::vector<double> exploit_probs{0, 0.5, 1};
};
struct QAverageCurve {
  double exploit_prob = 0;
  std::vector<std::int64_t> steps;
  // [player][checkpoint]
  std::vector<std::vector<MeanInterval>> start, visited;
};
struct QAverageResult {
  std::vector<QAverageCurve> curves;
  std::vector<double> exact_avg_q_start;  // mean of the exact Nash Q at the start, per player
  std::string runs_csv, summary_csv;
};
// Needs a step-limited base config (so all seeds share the checkpoint steps).
QAverageResult run_q_average_experiment(const StochasticGame& game, const QAverageConfig& config);

// ---- convergence and comparison ----
struct RunOutcome {
  std::string algorithm;
  int seed_index = 0;
  std::uint64_t seed = 0;
  bool equilibrium_match = false;
  bool equilibrium_match_any = false;  // with any of the analysis' equilibria (other rules)
  bool converged = false;              // nash_conv <= the tolerance
  double sup_norm_nearest = 0;
  double sup_norm = 0, nash_conv = 0, mean_path_length = 0;
  std::vector<double> avg_q_start;
  std::int64_t steps = 0, episodes = 0;
};
struct AlgorithmSummary {
  std::string algorithm;
  int runs = 0, matched = 0, matched_any = 0;
  ShareInterval share;  // of `matched`
  int converged = 0;    // runs with NashConv <= nash_conv_tolerance
  double nash_conv_tolerance = 0;
  ShareInterval converged_share;
  MeanInterval nash_conv;  // bootstrap interval (NashConv >= 0)
  MeanInterval sup_norm, path_length;
  double nash_conv_median = 0, nash_conv_max = 0;
  // sup-norm distance to the exact Nash Q at the start over steps: mean and band over seeds.
  std::vector<std::int64_t> steps;
  std::vector<MeanInterval> sup_norm_curve;
};
struct ComparisonResult {
  std::vector<RunOutcome> runs;
  std::vector<AlgorithmSummary> algorithms;
  std::string runs_csv, summary_csv, curves_csv;
};
using ConvergenceConfig = ExperimentSettings;
ComparisonResult run_convergence_experiment(const StochasticGame& game, const ConvergenceConfig& config);

struct CompareConfig : ExperimentSettings {
  std::vector<Algorithm> algorithms{
      Algorithm::kNashQ,         Algorithm::kIndependentQ,   Algorithm::kFriendQ,
      Algorithm::kFoeQ,          Algorithm::kCeqUtilitarian, Algorithm::kCeqEgalitarian,
      Algorithm::kCeqRepublican, Algorithm::kCeqLibertarian, Algorithm::kWolfPhc};
};
ComparisonResult run_compare_experiment(const StochasticGame& game, const CompareConfig& config);

}  // namespace nashgrid
