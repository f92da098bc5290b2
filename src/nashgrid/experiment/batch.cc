#include "nashgrid/experiment/batch.h"

#include <atomic>
#include <exception>
#include <mutex>
#include <thread>

#include "nashgrid/core/byte_pack.h"
#include "nashgrid/core/distributed.h"
#include "nashgrid/core/interrupt.h"

namespace nashgrid {
namespace {

// Under mpirun a rank's training results go to the other ranks in this form (the config is
// the one every rank holds).
void put(BytePacker& p, const CheckpointRecord& c) {
  p.put(c.step);
  p.put(c.episodes);
  p.put(c.avg_q_start);
  p.put(c.avg_q_visited);
  p.put(c.visited_entries);
  p.put(c.sup_norm);
  p.put(c.equilibrium_match);
  p.put(c.sup_norm_nearest);
  p.put(c.equilibrium_match_any);
}

void get(ByteReader& r, CheckpointRecord& c) {
  r.get(c.step);
  r.get(c.episodes);
  r.get(c.avg_q_start);
  r.get(c.avg_q_visited);
  r.get(c.visited_entries);
  r.get(c.sup_norm);
  r.get(c.equilibrium_match);
  r.get(c.sup_norm_nearest);
  r.get(c.equilibrium_match_any);
}

std::string pack(const TrainingResult& t) {
  BytePacker p;
  p.put(t.algorithm);
  p.put(t.steps);
  p.put(t.episodes);
  p.put(t.episode_returns);
  p.put(t.episode_discounted_returns);
  p.put<std::uint64_t>(t.checkpoints.size());
  for (const auto& c : t.checkpoints) put(p, c);
  p.put(t.start_q);
  p.put(t.start_strategies);
  p.put(t.start_joint_policy);
  put(p, t.final_metrics);
  p.put<char>(t.nash_conv ? 1 : 0);
  if (t.nash_conv) {
    p.put(t.nash_conv->profile_value);
    p.put(t.nash_conv->best_response_value);
    p.put(t.nash_conv->gain);
    p.put(t.nash_conv->total);
  }
  p.put(t.q);
  p.put(t.visits);
  return p.take();
}

TrainingResult unpack(const std::string& bytes, const TrainingConfig& config) {
  ByteReader r(bytes);
  TrainingResult t;
  t.config = config;
  r.get(t.algorithm);
  r.get(t.steps);
  r.get(t.episodes);
  r.get(t.episode_returns);
  r.get(t.episode_discounted_returns);
  t.checkpoints.resize(r.get<std::uint64_t>());
  for (auto& c : t.checkpoints) get(r, c);
  r.get(t.start_q);
  r.get(t.start_strategies);
  r.get(t.start_joint_policy);
  get(r, t.final_metrics);
  if (r.get<char>()) {
    t.nash_conv.emplace();
    r.get(t.nash_conv->profile_value);
    r.get(t.nash_conv->best_response_value);
    r.get(t.nash_conv->gain);
    r.get(t.nash_conv->total);
  }
  r.get(t.q);
  r.get(t.visits);
  return t;
}

}  // namespace

std::int64_t planned_steps(const TrainingConfig& c) { return c.steps > 0 ? c.steps : c.episodes; }

std::vector<TrainingResult> run_batch(const StochasticGame& game, const std::vector<TrainingConfig>& configs,
                                      const ExactReference* exact, int jobs, ProgressBar* progress) {
  if (Communicator& ranks = current_communicator(); ranks.size() > 1) {
    // Under mpirun: each rank trains its block of the configs (on its threads), every result
    // reaches every rank; the seeds are the configs', so the results are one process's.
    auto packed = share_item_blocks(ranks, configs.size(), [&](std::size_t lo, std::size_t hi) {
      const std::vector<TrainingConfig> mine(configs.begin() + static_cast<std::ptrdiff_t>(lo),
                                             configs.begin() + static_cast<std::ptrdiff_t>(hi));
      std::vector<std::string> out;
      for (const auto& t : run_batch(game, mine, exact, jobs, progress)) out.push_back(pack(t));
      return out;
    });
    std::vector<TrainingResult> results;
    for (std::size_t i = 0; i < configs.size(); ++i) results.push_back(unpack(packed[i], configs[i]));
    return results;
  }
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
