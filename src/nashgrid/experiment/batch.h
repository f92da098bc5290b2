// Many training runs (settings x seeds) on worker threads. Each run's seed is derived from
// the batch's base seed and the run's seed index only (Rng::derive_seed), and results are
// gathered in the order of the configs, so the outcome never depends on --jobs.
#pragma once

#include <vector>

#include "nashgrid/experiment/progress.h"
#include "nashgrid/experiment/training.h"

namespace nashgrid {

// The seed of the k-th seed of a batch with base seed `seed` (`train --seed S` is k = 0).
inline std::uint64_t run_seed(std::uint64_t seed, std::uint64_t k) { return Rng::derive_seed(seed, k); }

// jobs <= 0 means one per hardware thread. `progress` may be null. The first exception a
// run throws is rethrown after every worker stopped; a signal noted by core/interrupt.h
// (Ctrl-C where the command installed the handlers) stops every run within 16,384 steps and
// throws Interrupted.
std::vector<TrainingResult> run_batch(const StochasticGame& game, const std::vector<TrainingConfig>& configs,
                                      const ExactReference* exact, int jobs, ProgressBar* progress = nullptr);

// Steps a config will take, for progress bars (episode-limited runs count episodes x cap
// at most; they report what they did).
std::int64_t planned_steps(const TrainingConfig& config);

}  // namespace nashgrid
