// Training runs shared over K ranks (core/distributed.h; `mpirun -np K nashgrid experiment`):
// the ranks as K threads of one process, each calling run_batch as an MPI rank would. Every
// rank must end with every run's result exactly as one process computes it: the same bytes
// in every result file.
#include <gtest/gtest.h>

#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "nashgrid/analysis/test_games.h"
#include "nashgrid/core/distributed.h"
#include "nashgrid/experiment/batch.h"
#include "nashgrid/experiment/result_files.h"

namespace nashgrid {
namespace {

std::string all_outputs(const StochasticGame& g, const TrainingResult& r) {
  return episodes_csv(r) + checkpoints_csv(r, g.num_players()) + summary_json(g, r, "x") + q_json(g, r);
}

TEST(DistributedBatch, EveryRankHoldsEveryRunAsOneProcessComputesIt) {
  auto g = test_games::corridor_game(3, 2, Rational(9, 10));
  std::vector<TrainingConfig> configs;
  for (auto algo : {Algorithm::kNashQ, Algorithm::kIndependentQ, Algorithm::kWolfPhc})
    for (int k = 0; k < 2; ++k) {
      TrainingConfig c;
      c.learner.algorithm = algo;
      c.steps = 2000;
      c.exploit_prob = 0.5;
      c.metrics_every = 250;
      c.max_episode_steps = 50;
      c.keep_tables = k == 1;
      c.seed = run_seed(42, k);
      configs.push_back(c);
    }
  auto exact = exact_reference(g, {});
  const auto one = run_batch(g, configs, &exact, 1);
  std::vector<std::string> expected;
  for (const auto& r : one) expected.push_back(all_outputs(g, r));
  ASSERT_NE(expected[0], expected[1]);  // different seeds: a mix-up would show
  for (int K : {2, 3, 7}) {             // 7 ranks for 6 runs: one rank has none
    ThreadGroup group(K);
    std::vector<std::vector<std::string>> got(K);
    std::vector<std::thread> ts;
    for (int r = 0; r < K; ++r)
      ts.emplace_back([&, r] {
        ScopedCommunicator use(group.rank(r));
        for (const auto& t : run_batch(g, configs, &exact, 2)) got[r].push_back(all_outputs(g, t));
      });
    for (auto& t : ts) t.join();
    for (int r = 0; r < K; ++r) {
      EXPECT_GT(group.rank(r).bytes_received(), 0u);
      EXPECT_EQ(got[r], expected) << K << " " << r;
    }
  }
}

TEST(DistributedBatch, ABadConfigFailsEveryRankAlike) {
  auto g = test_games::corridor_game(2, 2, Rational(9, 10));
  std::vector<TrainingConfig> configs(4);
  for (auto& c : configs) c.steps = 100;
  configs[3].exploit_prob = 1.5;  // refused by the run, on the last rank
  std::string one;
  try {
    run_batch(g, configs, nullptr, 1);
  } catch (const InputError& e) {
    one = e.what();
  }
  ASSERT_FALSE(one.empty());
  ThreadGroup group(2);
  std::vector<std::string> got(2);
  std::vector<std::thread> ts;
  for (int r = 0; r < 2; ++r)
    ts.emplace_back([&, r] {
      ScopedCommunicator use(group.rank(r));
      try {
        run_batch(g, configs, nullptr, 1);
      } catch (const InputError& e) {
        got[r] = e.what();
      }
    });
  for (auto& t : ts) t.join();
  EXPECT_EQ(got[0], one);
  EXPECT_EQ(got[1], one);
}

}  // namespace
}  // namespace nashgrid
