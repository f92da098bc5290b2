#include "nashgrid/experiment/batch.h"

#include <atomic>
#include <exception>
#include <mutex>
#include <thread>

#include "nashgrid/core/interrupt.h"

namespace nashgrid {

std::int64_t planned_steps(const TrainingConfig& c) { return c.steps > 0 ? c.steps : c.episodes; }

std::vector<TrainingResult> run_batch(const StochasticGame& game, const std::vector<TrainingConfig>& configs,
                                      const ExactReference* exact, int jobs, ProgressBar* progress) {
  std::vector<TrainingResult> results(configs.size());
  if (jobs <= 0) jobs = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  jobs = std::min<int>(jobs, static_cast<int>(std::max<std::size_t>(configs.size(), 1)));
  std::atomic<std::size_t> next{0};
  std::atomic<bool> failed{false};
  std::exception_ptr error;
  std::mutex error_mutex;
  auto worker = [&] {
    for (;;) {
      std::size_t i = next++;
      if (i >= configs.size() || failed) return;
      try {
        TrainingRun run(game, configs[i], exact);
        while (!run.done()) {
          std::int64_t n = run.advance(1 << 14);
          if (progress && configs[i].steps > 0) progress->add(n);
          throw_if_interrupted("the batch of training runs");  // Ctrl-C (where a command listens)
        }
        if (progress && configs[i].steps <= 0) progress->add(configs[i].episodes);
        results[i] = run.finish();
      } catch (...) {
        std::lock_guard lock(error_mutex);
        if (!error) error = std::current_exception();
        failed = true;
        return;
      }
    }
  };
  if (jobs == 1) {
    worker();
  } else {
    std::vector<std::thread> threads;
    for (int t = 0; t < jobs; ++t) threads.emplace_back(worker);
    for (auto& t : threads) t.join();
  }
  if (error) std::rethrow_exception(error);
  return results;
}

}  // namespace nashgrid
