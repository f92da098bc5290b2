#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "nashgrid/analysis/nash_value_iteration.h"
#include "nashgrid/analysis/test_games.h"
#include "nashgrid/core/atomic_file.h"
#include "nashgrid/core/error.h"
#include "nashgrid/core/random.h"
#include "nashgrid/experiment/batch.h"
#include "nashgrid/experiment/checkpoint_files.h"
#include "nashgrid/experiment/experiments.h"
#include "nashgrid/experiment/result_files.h"
#include "nashgrid/experiment/statistics.h"
#include "nashgrid/experiment/training.h"
#include "nashgrid/game/compile.h"
#include "nashgrid/learning/state_io.h"
#include "nashgrid/scenario/loader.h"

namespace nashgrid {
namespace {

TrainingConfig small_config(Algorithm algo, std::int64_t steps, double exploit) {
  TrainingConfig c;
  c.learner.algorithm = algo;
  c.steps = steps;
  c.exploit_prob = exploit;
  c.metrics_every = 250;
  c.max_episode_steps = 50;
  return c;
}

std::string all_outputs(const StochasticGame& g, const TrainingResult& r) {
  return episodes_csv(r) + checkpoints_csv(r, g.num_players()) + summary_json(g, r, "x") + q_json(g, r);
}

TEST(Statistics, StudentQuantilesAndIntervals) {
  // Tabulated t_{0.975, df}: 12.7062047, 4.3026527, 2.2281389; the normal limit 1.959964.
  EXPECT_NEAR(student_t_quantile(0.975, 1), 12.706204736, 1e-6);
  EXPECT_NEAR(student_t_quantile(0.975, 2), 4.302652730, 1e-6);
  EXPECT_NEAR(student_t_quantile(0.975, 10), 2.228138852, 1e-6);
  EXPECT_NEAR(student_t_quantile(0.975, 1e7), 1.959964, 1e-5);
  EXPECT_NEAR(incomplete_beta(2, 3, 0.4), 0.5248, 1e-12);  // 1 - sum_{k<2} C(4,k) .4^k .6^(4-k)
  // {1, 2, 3}: mean 2, sd 1, half width 4.3026527 / sqrt(3).
  std::vector<double> x{1, 2, 3};
  auto m = mean_interval95(x);
  EXPECT_DOUBLE_EQ(m.mean, 2);
  EXPECT_NEAR(m.sd, 1, 1e-15);
  EXPECT_NEAR(m.high - m.mean, 4.302652730 / std::sqrt(3.0), 1e-6);
  // Wilson, 5 of 10: centre 0.5, half width 1.96 sqrt(.025 + .0096) / 1.384 = 0.2366...
  auto w = wilson_interval95(5, 10);
  EXPECT_NEAR(w.low, 0.236593, 1e-5);
  EXPECT_NEAR(w.high, 0.763407, 1e-5);
  EXPECT_DOUBLE_EQ(geometric_mle(4), 0.25);
  EXPECT_DOUBLE_EQ(geometric_pmf(0.25, 3), 0.75 * 0.75 * 0.25);
}

TEST(Statistics, BootstrapIntervalStaysInTheRangeOfTheData) {
  // Nine runs at NashConv 0 and one at 1000: mean 100, and mean +- t sd reaches below 0 (sd =
  // 316.2, half width 2.262 * 316.2 / sqrt(10) = 226.2), which NashConv cannot. Resampling
  // draws the outlier k times out of 10 with k ~ Binomial(10, 1/10): the resampled means are
  // 100 k, so the ends are multiples of 100 inside [0, 1000], the lower one 0 (P(k = 0) =
  // 0.349 > 2.5%) and the upper one 300 (P(k <= 2) = 0.930, P(k <= 3) = 0.987).
  std::vector<double> x(9, 0.0);
  x.push_back(1000);
  auto t = mean_interval95(x);
  EXPECT_LT(t.low, 0);
  auto b = bootstrap_mean_interval95(x, 7);
  EXPECT_DOUBLE_EQ(b.mean, 100);
  EXPECT_EQ(b.low, 0);
  EXPECT_EQ(b.high, 300);
  EXPECT_EQ(b.n, 10u);
  // Same seed, same interval; a constant sample has a zero-width one; NaN is dropped.
  auto again = bootstrap_mean_interval95(x, 7);
  EXPECT_EQ(again.low, b.low);
  EXPECT_EQ(again.high, b.high);
  std::vector<double> c{2, 2, 2, std::nan("")};
  auto bc = bootstrap_mean_interval95(c, 1);
  EXPECT_EQ(bc.n, 3u);
  EXPECT_EQ(bc.low, 2);
  EXPECT_EQ(bc.high, 2);
}

TEST(Statistics, BootstrapAgreesWithTheTIntervalOnASymmetricSample) {
  // Two independent methods on a sample where both are valid: 200 draws of a uniform
  // variable on [0, 1]; the bootstrap's ends lie within 15% of the t interval's half width
  // of the t interval's ends.
  Rng rng(11);
  std::vector<double> x(200);
  for (double& v : x) v = rng.uniform01();
  auto t = mean_interval95(x);
  auto b = bootstrap_mean_interval95(x, 3);
  const double half = t.high - t.mean;
  EXPECT_NEAR(b.low, t.low, 0.15 * half);
  EXPECT_NEAR(b.high, t.high, 0.15 * half);
  EXPECT_LE(b.low, b.mean);
  EXPECT_GE(b.high, b.mean);
}

// A room of the analyze soak test where value iteration under first:0 cycles: the reference
// is then the fixed point of the first fallback rule that has one (as analyze picks it), and
// says so; its start-state table is that rule's, computed again here.
TEST(Training, ExactReferenceFallsBackToTheNextRuleWithAFixedPoint) {
  const StochasticGame g =
      compile(load_scenario(std::string(NASHGRID_SOURCE_DIR) + "/tests/data/scenarios/soak-4.yaml"));
  NashValueIterationOptions o;
  o.selection = SelectionRule::parse("first:0");
  ASSERT_FALSE(nash_value_iteration(g, o).converged);  // the premise of the test
  const ExactReference ref = exact_reference(g, o.selection);
  ASSERT_NE(ref.rule, "first:0");
  EXPECT_NE(ref.note.find("no fixed point under first:0"), std::string::npos) << ref.note;
  EXPECT_NE(ref.note.find(ref.rule), std::string::npos) << ref.note;
  o.selection = SelectionRule::parse(ref.rule);
  const auto vi = nash_value_iteration(g, o);
  ASSERT_TRUE(vi.converged);
  const StateId s0 = g.start_state();
  const std::size_t n = static_cast<std::size_t>(g.num_players());
  const std::vector<double> q(
      vi.q.begin() + static_cast<long>(g.joint_offset(s0) * n),
      vi.q.begin() + static_cast<long>((g.joint_offset(s0) + g.num_joint_actions(s0)) * n));
  EXPECT_EQ(ref.start_q, q);
  // A rule that converges keeps itself as the reference, with no note.
  const ExactReference same = exact_reference(g, o.selection);
  EXPECT_EQ(same.rule, ref.rule);
  EXPECT_TRUE(same.note.empty());
}

// The corridor game with k1 = k2 = 1 is one step long: from (a0, b0) the only joint action
// (Fwd, Fwd) ends the game paying 100 to both, so every episode has length 1, Q = (100, 100)
// after the first step (alpha = 1), and the exact Nash Q is the same.
TEST(Training, MetricsOfAOneStepGameByHand) {
  auto g = test_games::corridor_game(1, 1, Rational(9, 10));
  auto exact = exact_reference(g, {});
  ASSERT_EQ(exact.start_q, (std::vector<double>{100, 100}));
  TrainingConfig c = small_config(Algorithm::kNashQ, 10, 0.5);
  c.metrics_every = 5;
  auto r = train(g, c, &exact);
  ASSERT_EQ(r.episodes.size(), 10u);
  for (std::size_t e = 0; e < r.episodes.size(); ++e) {
    EXPECT_EQ(r.episodes[e].length, 1);
    EXPECT_FALSE(r.episodes[e].truncated);
    EXPECT_EQ(r.returns(e, 2)[0], 100);
    EXPECT_EQ(r.returns(e, 2)[1], 100);
    EXPECT_EQ(r.discounted_returns(e, 2)[1], 100);  // paid on the first move: beta^0
  }
  ASSERT_EQ(r.checkpoints.size(), 2u);  // steps 5 and 10
  EXPECT_EQ(r.checkpoints[0].step, 5);
  EXPECT_EQ(r.checkpoints[1].avg_q_start, (std::vector<double>{100, 100}));
  EXPECT_EQ(r.checkpoints[1].visited_entries, 1u);
  EXPECT_EQ(r.final_metrics.sup_norm, 0);
  EXPECT_EQ(r.final_metrics.equilibrium_match, 1);
  ASSERT_TRUE(r.nash_conv.has_value());
  EXPECT_NEAR(r.nash_conv->total, 0, 1e-12);
}

// corridor(2, 2): two steps to either goal whatever happens... with Back allowed from cell 1.
// Explore-only runs with an episode cap of 1 step never finish an episode: all are cut.
// episodes.csv is formatted in place, in pieces of ~1 MiB, with integral values printed as
// integers: the text must be what formatting every field with number_text gives, for values
// at the edges of that shortcut (-0, 2^53, 1e16, NaN, tiny and huge numbers), over enough
// rows to cross several pieces, and the file must hold the same bytes.
TEST(ResultFiles, EpisodesCsvIsNumberTextOfEveryField) {
  const std::vector<double> edges = {0.0,
                                     -0.0,
                                     1.0,
                                     -1.0,
                                     100,
                                     99,
                                     0.1,
                                     94.14801494009998,
                                     1e15,
                                     1e16,
                                     -1e16,
                                     0x1p53,
                                     0x1p53 - 1,
                                     -0x1p53 + 1,
                                     0x1p53 + 2,
                                     1e300,
                                     5e-324,
                                     -2.5,
                                     1e-5,
                                     std::nan(""),
                                     123456789012345.0,
                                     1234567890123456.7};
  Rng rng(21);
  TrainingResult r;
  const std::size_t n = 3, rows = 60000;
  for (std::size_t i = 0; i < rows; ++i) {
    r.episodes.push_back({static_cast<std::int64_t>(i), static_cast<std::int64_t>(rng.uniform_int(1 << 20)),
                          rng.uniform_int(2) == 1});
    for (std::size_t p = 0; p < 2 * n; ++p) {
      const std::uint64_t k = rng.uniform_int(3);
      double v =
          k == 0   ? edges[rng.uniform_int(edges.size())]
          : k == 1 ? std::floor((rng.uniform01() - 0.5) * 1e6)
                   : (rng.uniform01() - 0.5) * std::pow(10.0, static_cast<double>(rng.uniform_int(40)) - 20);
      (p < n ? r.episode_returns : r.episode_discounted_returns).push_back(v);
    }
  }
  std::string expected =
      "episode,length,truncated,return_1,return_2,return_3,discounted_return_1,"
      "discounted_return_2,discounted_return_3\n";
  for (std::size_t i = 0; i < rows; ++i) {
    const auto& e = r.episodes[i];
    expected += std::to_string(e.episode) + "," + std::to_string(e.length) + "," + (e.truncated ? "1" : "0");
    for (double v : r.returns(i, n)) expected += "," + number_text(v);
    for (double v : r.discounted_returns(i, n)) expected += "," + number_text(v);
    expected += "\n";
  }
  ASSERT_GT(expected.size(), std::size_t{3} << 20);
  EXPECT_EQ(episodes_csv(r), expected);
  const auto file =
      std::filesystem::temp_directory_path() / ("nashgrid_episodes_" + std::to_string(::getpid()));
  write_file_atomically_in_pieces(file, [&r](const PieceWriter& write) { write_episodes_csv(r, write); });
  EXPECT_EQ(read_file(file), expected);
  std::filesystem::remove(file);
}

// A producer that fails leaves the target as it was and no temporary behind.
TEST(ResultFiles, FailedProducerReplacesNothing) {
  const auto dir = std::filesystem::temp_directory_path() / ("nashgrid_pieces_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  write_file_atomically(dir / "f", "old");
  EXPECT_THROW(write_file_atomically_in_pieces(dir / "f",
                                               [](const PieceWriter& write) {
                                                 write("new, half");
                                                 throw SolverError("not finite");
                                               }),
               SolverError);
  EXPECT_EQ(read_file(dir / "f"), "old");
  int files = 0;
  for ([[maybe_unused]] const auto& e : std::filesystem::directory_iterator(dir)) ++files;
  EXPECT_EQ(files, 1);
  std::filesystem::remove_all(dir);
}

TEST(Training, EpisodeCapCutsEpisodes) {
  auto g = test_games::corridor_game(3, 3, Rational(9, 10));
  TrainingConfig c = small_config(Algorithm::kNashQ, 20, 0.0);
  c.max_episode_steps = 1;
  auto r = train(g, c, nullptr);
  ASSERT_EQ(r.episodes.size(), 20u);
  for (const auto& e : r.episodes) EXPECT_TRUE(e.truncated);
  EXPECT_TRUE(std::isnan(r.final_metrics.sup_norm));
  EXPECT_EQ(r.final_metrics.equilibrium_match, -1);
}

TEST(Training, RefusesBadSettings) {
  auto g = test_games::corridor_game(2, 2, Rational(9, 10));
  TrainingConfig c = small_config(Algorithm::kNashQ, 0, 0.5);
  EXPECT_THROW(TrainingRun(g, c, nullptr), InputError);
  c = small_config(Algorithm::kNashQ, 10, 1.5);
  EXPECT_THROW(TrainingRun(g, c, nullptr), InputError);
}

// The same seeds give byte-identical files with one and with two worker threads.
TEST(Batch, ResultsDoNotDependOnTheNumberOfThreads) {
  auto g = test_games::corridor_game(3, 2, Rational(9, 10));
  std::vector<TrainingConfig> configs;
  for (auto algo : {Algorithm::kNashQ, Algorithm::kIndependentQ, Algorithm::kFriendQ, Algorithm::kWolfPhc})
    for (int k = 0; k < 2; ++k) {
      auto c = small_config(algo, 3000, 0.5);
      c.seed = run_seed(42, k);
      configs.push_back(c);
    }
  auto exact = exact_reference(g, {});
  auto one = run_batch(g, configs, &exact, 1);
  auto two = run_batch(g, configs, &exact, 2);
  ASSERT_EQ(one.size(), two.size());
  for (std::size_t i = 0; i < one.size(); ++i) EXPECT_EQ(all_outputs(g, one[i]), all_outputs(g, two[i])) << i;
  // Different seeds do give different runs (the check above is not vacuous).
  EXPECT_NE(episodes_csv(one[0]), episodes_csv(one[1]));
}

// A run interrupted at any step and restored from its checkpoint ends with the same files.
TEST(Training, ResumedRunEndsWithIdenticalFiles) {
  auto g = test_games::corridor_game(3, 3, Rational(9, 10));
  auto exact = exact_reference(g, {});
  for (auto algo : {Algorithm::kNashQ, Algorithm::kIndependentQ, Algorithm::kWolfPhc}) {
    auto c = small_config(algo, 4000, 0.7);
    c.seed = 5;
    const std::string whole = all_outputs(g, train(g, c, &exact));
    for (std::int64_t cut : {1, 777, 2500}) {
      TrainingRun first(g, c, &exact);
      first.advance(cut);
      const std::string ckpt = first.checkpoint();
      TrainingRun second(g, c, &exact);
      second.restore(ckpt, "mem");
      while (!second.done()) second.advance(1000);
      EXPECT_EQ(all_outputs(g, second.finish()), whole) << algorithm_name(algo) << " cut at " << cut;
    }
  }
  // Another run's checkpoint is refused.
  auto c = small_config(Algorithm::kNashQ, 4000, 0.7);
  TrainingRun a(g, c, &exact);
  a.advance(10);
  c.seed = 6;
  TrainingRun b(g, c, &exact);
  EXPECT_THROW(b.restore(a.checkpoint(), "other.ckpt"), InputError);
  EXPECT_THROW(b.restore("garbage", "bad.ckpt"), InputError);
}

// Checkpoints saved in two files (experiment/checkpoint_files.h): the state replaced at every
// save, the records appended. A run saved several times, killed after the history of one more
// save was appended but before its state replaced the old one, resumes from the last state
// and ends with the files of the uninterrupted run; the history is then rewritten to match.
TEST(Training, CheckpointFilesAppendTheHistoryAndResumeExactly) {
  auto g = test_games::corridor_game(3, 3, Rational(9, 10));
  auto exact = exact_reference(g, {});
  auto c = small_config(Algorithm::kNashQ, 6000, 0.7);
  c.seed = 9;
  c.metrics_every = 250;
  const std::string whole = all_outputs(g, train(g, c, &exact));
  const auto dir =
      std::filesystem::temp_directory_path() / ("nashgrid-ckfiles-" + std::to_string(::getpid()));
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  // Three saves, then a fourth that dies between its two writes: its chunk is appended to the
  // history, its state never replaces the third's.
  const auto three_saves_and_a_chunk = [&](bool bogus) {
    TrainingRun run(g, c, &exact);
    CheckpointFiles files(dir);
    for (int i = 0; i < 3; ++i) {
      run.advance(900);
      files.save(run);
    }
    const std::size_t e3 = run.episodes_recorded(), r3 = run.metric_records();
    const auto before = std::filesystem::file_size(dir / "checkpoint.history");
    run.advance(900);
    std::ofstream(dir / "checkpoint.history", std::ios::app | std::ios::binary)
        << run.history_since(bogus ? e3 / 2 : e3, r3);
    EXPECT_GT(std::filesystem::file_size(dir / "checkpoint.history"), before);
  };
  // Records past the state's are dropped, even a chunk that does not follow on.
  three_saves_and_a_chunk(true);
  {
    TrainingRun run(g, c, &exact);
    CheckpointFiles files(dir);
    files.restore(run);
    EXPECT_EQ(run.steps_done(), 2700);
  }
  // A history that lost records the state counts on is refused, naming the file.
  three_saves_and_a_chunk(false);
  const std::string full = read_file(dir / "checkpoint.history");
  std::ofstream(dir / "checkpoint.history", std::ios::binary | std::ios::trunc)
      << full.substr(0, full.size() / 3);
  {
    TrainingRun run(g, c, &exact);
    CheckpointFiles files(dir);
    EXPECT_THROW(files.restore(run), InputError);
  }
  three_saves_and_a_chunk(false);
  TrainingRun run(g, c, &exact);
  CheckpointFiles files(dir);
  files.restore(run);
  EXPECT_EQ(run.steps_done(), 2700);
  EXPECT_EQ(read_file(dir / "checkpoint.history"), run.history_since(0, 0));  // the extra chunk is gone
  // Saves in the background (as `train` makes them) resume the same way.
  while (!run.done()) {
    run.advance(700);
    if (!run.done()) files.save_in_background(run);
    if (run.steps_done() == 4100) {
      files.wait();
      TrainingRun other(g, c, &exact);
      CheckpointFiles(dir).restore(other);
      EXPECT_EQ(other.steps_done(), 4100);
      while (!other.done()) other.advance(1000);
      EXPECT_EQ(all_outputs(g, other.finish()), whole);
    }
  }
  files.wait();
  EXPECT_EQ(all_outputs(g, run.finish()), whole);
  files.remove();
  EXPECT_FALSE(std::filesystem::exists(dir / "checkpoint.ckpt"));
  EXPECT_FALSE(std::filesystem::exists(dir / "checkpoint.history"));
  // A background save that fails says so at the next call (here: its folder is a file).
  std::ofstream(dir / "a-file") << "x";
  CheckpointFiles broken(dir / "a-file" / "sub");
  TrainingRun fresh(g, c, &exact);
  broken.save_in_background(fresh);
  EXPECT_THROW(broken.wait(), IoError);
  broken.wait();  // the error is reported once
  std::filesystem::remove_all(dir);
}

// Issue 10, items 11 and 12: a damaged checkpoint is refused in one line naming the file and
// the byte where the damage is found: the block whose checksum fails (a changed byte in the
// state file, in the second chunk of the history), the item that is wrong in a block whose
// checksum holds, a file cut short. A checkpoint of the text formats (1 to 5) says so.
TEST(Training, DamagedCheckpointNamesFileAndByte) {
  auto g = test_games::corridor_game(3, 3, Rational(9, 10));
  auto exact = exact_reference(g, {});
  auto c = small_config(Algorithm::kNashQ, 6000, 0.7);
  c.metrics_every = 250;
  const auto dir =
      std::filesystem::temp_directory_path() / ("nashgrid-ckdamage-" + std::to_string(::getpid()));
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  const auto state = dir / "checkpoint.ckpt", history = dir / "checkpoint.history";
  std::size_t first_chunk = 0;
  const auto two_saves = [&] {
    TrainingRun run(g, c, &exact);
    CheckpointFiles files(dir);
    run.advance(2000);
    files.save(run);
    first_chunk = std::filesystem::file_size(history);
    run.advance(1000);
    files.save(run);
  };
  const auto expect_error = [&](const std::filesystem::path& file, const std::string& says,
                                const char* what) {
    TrainingRun run(g, c, &exact);
    CheckpointFiles files(dir);
    try {
      files.restore(run);
      ADD_FAILURE() << "no error for " << what;
    } catch (const InputError& e) {
      EXPECT_EQ(e.where().file, file.string()) << what << ": " << e.what();
      EXPECT_NE(std::string(e.what()).find(says), std::string::npos) << what << ": " << e.what();
      EXPECT_EQ(std::string(e.what()).find('\n'), std::string::npos) << e.what();
    }
  };
  const auto flip = [](const std::filesystem::path& file, std::size_t at) {
    std::string bytes = read_file(file);
    ASSERT_LT(at, bytes.size());
    bytes[at] = static_cast<char>(bytes[at] ^ 0x10);
    std::ofstream(file, std::ios::binary | std::ios::trunc) << bytes;
  };
  two_saves();
  {  // the files as saved restore (the cases below fail because of the damage alone)
    TrainingRun run(g, c, &exact);
    CheckpointFiles files(dir);
    files.restore(run);
    EXPECT_EQ(run.steps_done(), 3000);
  }
  flip(state, std::filesystem::file_size(state) / 2);
  expect_error(state, "byte 0: checkpoint is damaged or from another run: checksum mismatch", "state");
  two_saves();
  const auto history_size = std::filesystem::file_size(history);
  ASSERT_GT(history_size, first_chunk + 40);
  flip(history, first_chunk + 30);
  expect_error(
      history,
      "byte " + std::to_string(first_chunk) + ": checkpoint is damaged or from another run: checksum",
      "history");
  two_saves();
  std::filesystem::resize_file(history, history_size - 3);
  expect_error(history,
               "byte " + std::to_string(first_chunk) +
                   ": checkpoint is damaged or from another run: the file "
                   "ends inside a block",
               "history cut short");
  // A block whose checksum holds but whose second section is not the one expected: the byte
  // of that item (20 header bytes, then '#', a length byte and the 23 letters of the first tag).
  StateWriter w;
  w.tag("nashgrid-training-state");
  w.tag("counters");
  std::ofstream(state, std::ios::binary | std::ios::trunc) << w.bytes();
  expect_error(state, "byte 45: checkpoint is damaged or from another run: expected section 'identity'",
               "item");
  // Format 5 and earlier were text.
  std::ofstream(state, std::ios::binary | std::ios::trunc)
      << "\n#nashgrid-training-checkpoint-v5\n#identity 3 a b c\n";
  expect_error(state,
               "this checkpoint is in the text format of an earlier version of nashgrid "
               "(nashgrid-training-checkpoint-v5); this version reads its binary format 6 only: run the "
               "training again without --resume",
               "text format");
  std::filesystem::remove_all(dir);
}

TEST(Experiments, PathLengthSummarisesEverySetting) {
  auto g = test_games::corridor_game(2, 2, Rational(9, 10));
  PathLengthConfig c;
  c.base = small_config(Algorithm::kNashQ, 0, 0);
  c.base.episodes = 30;
  c.exploit_probs = {0, 0.5};
  c.seeds = 3;
  auto r = run_path_length_experiment(g, c);
  ASSERT_EQ(r.settings.size(), 2u);
  for (const auto& s : r.settings) {
    EXPECT_EQ(s.episodes, 90);
    EXPECT_EQ(s.run_means.size(), 3u);
    std::int64_t total = 0;
    for (auto [len, count] : s.histogram) {
      EXPECT_GE(len, 2);  // no goal is closer than two steps
      total += count;
    }
    EXPECT_EQ(total + s.truncated, s.episodes);
    EXPECT_EQ(s.geometric_shift, s.histogram.begin()->first);
    EXPECT_NEAR(s.geometric_p, 1 / (s.pooled_mean - static_cast<double>(s.geometric_shift) + 1), 1e-15);
    EXPECT_LE(s.mean.low, s.mean.mean);
    EXPECT_GE(s.mean.high, s.mean.mean);
  }
  EXPECT_EQ(std::count(r.runs_csv.begin(), r.runs_csv.end(), '\n'), 1 + 6);
}

TEST(Experiments, QAverageCurvesShareTheirSteps) {
  auto g = test_games::corridor_game(2, 3, Rational(9, 10));
  QAverageConfig c;
  c.base = small_config(Algorithm::kNashQ, 2000, 0.5);
  c.base.metrics_every = 500;
  c.exploit_probs = {0, 1};
  c.seeds = 2;
  auto r = run_q_average_experiment(g, c);
  ASSERT_EQ(r.curves.size(), 2u);
  EXPECT_EQ(r.curves[0].steps, (std::vector<std::int64_t>{500, 1000, 1500, 2000}));
  ASSERT_EQ(r.exact_avg_q_start.size(), 2u);
  // summary: header + 2 settings x 4 steps x 2 players x 2 measures.
  EXPECT_EQ(std::count(r.summary_csv.begin(), r.summary_csv.end(), '\n'), 1 + 32);
}

// Nash-Q with plenty of exploration on the built-in scenarios: the learned start-state Q
// comes within a stated tolerance of the exact Nash Q of the analysis. Both games are
// deterministic, so with a constant rate the targets carry no noise and the table contracts
// to a fixed point geometrically; the default 1/n rate would need far longer (with beta =
// 0.99 its error shrinks roughly like n^-(1-beta): after 3e5 steps it is still ~10 on gg1).
TrainingResult train_scenario(const std::string& scenario, const std::string& selection, double exploit) {
  auto game = compile(load_scenario(scenario));
  TrainingConfig c;
  c.learner.alpha = LearningRate::parse("constant:0.5");
  c.learner.selection = SelectionRule::parse(selection);
  c.steps = 50000;
  c.exploit_prob = exploit;
  c.seed = run_seed(1, 0);  // = nashgrid train --seed 1
  c.metrics_every = c.steps;
  c.keep_tables = false;
  auto exact = exact_reference(game, c.learner.selection);
  return train(game, c, &exact);
}

TEST(NashQOnScenarios, HuWellmanGridGame1LearnsTheExactStartQ) {
  // Measured: |Q - Q*|_inf = 4.3e-14 at the start after 50000 explore-only steps.
  auto r = train_scenario("hu-wellman-gg1", "welfare", 0.0);
  EXPECT_LT(r.final_metrics.sup_norm, 1e-9);
  EXPECT_EQ(r.final_metrics.equilibrium_match, 1);
  EXPECT_NEAR(r.nash_conv->total, 0, 1e-9);
}

TEST(NashQOnScenarios, Paper1LearnsTheExactStartQWithThePapersRule) {
  // Lemke-Howson's first equilibrium from label 0, half exploring, half exploiting.
  // Measured: |Q - Q*|_inf = 2.8e-14 after 50000 steps.
  auto r = train_scenario("paper-1", "first", 0.5);
  EXPECT_LT(r.final_metrics.sup_norm, 1e-9);
  EXPECT_EQ(r.final_metrics.equilibrium_match, 1);
  EXPECT_NEAR(r.nash_conv->total, 0, 1e-9);
}

// A finding, pinned so that a change is noticed: on gg1 with the paper's rule (first from
// label 0), Nash-Q settles on a *different* stationary equilibrium than Nash value iteration
// with the same rule. Value iteration's tables make Lemke-Howson pick the asymmetric
// equilibrium in which robot 1 never arrives (Q*(s0; Up, Up) = (0, 97.0299)), while the
// learned tables, approached through other intermediate values, lead it to a symmetric one.
// The learned profile is still an exact equilibrium of the game (NashConv 0) and its stage
// policy at the start is one of the exact stage equilibria; only the Q tables differ.
TEST(NashQOnScenarios, HuWellmanGridGame1WithLabel0FindsAnotherEquilibrium) {
  auto r = train_scenario("hu-wellman-gg1", "first", 0.0);
  EXPECT_NEAR(r.final_metrics.sup_norm, 97.0299, 1e-6);
  // ... and it is one that value iteration reaches under another rule.
  EXPECT_LT(r.final_metrics.sup_norm_nearest, 1e-9);
  EXPECT_EQ(r.final_metrics.equilibrium_match_any, 1);
  EXPECT_EQ(r.final_metrics.equilibrium_match, 1);
  EXPECT_NEAR(r.nash_conv->total, 0, 1e-9);
}

}  // namespace
}  // namespace nashgrid
