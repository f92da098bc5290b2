// The `nashgrid train` and `experiment` commands end to end: files, input errors, a run
// killed (SIGKILL) mid-way and resumed from its checkpoint ending with the same files, and
// experiment CSV independent of --jobs.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>

#include "nashgrid/core/atomic_file.h"

namespace nashgrid {
namespace {

namespace fs = std::filesystem;

fs::path fresh_dir(const std::string& name) {
  fs::path d = fs::temp_directory_path() / ("nashgrid-train-test-" + std::to_string(::getpid()) + "-" + name);
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

// Runs a shell command line; returns the exit status.
int sh(const std::string& cmd) {
  int status = std::system(cmd.c_str());
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

const std::string kBin = NASHGRID_BINARY;

TEST(TrainCommand, WritesItsFourFiles) {
  auto d = fresh_dir("files");
  ASSERT_EQ(sh(kBin + " train paper-1 --steps 20000 --alpha constant:0.5 --quiet --out " + d.string() +
               " > " + (d / "stdout").string()),
            0);
  for (auto f : {"episodes.csv", "checkpoints.csv", "summary.json", "q.json"})
    EXPECT_TRUE(fs::exists(d / f)) << f;
  auto j = nlohmann::json::parse(read_file(d / "summary.json"));
  ASSERT_TRUE(j["row_actions"].is_array());
  const std::size_t rows = j["row_actions"].size(), cols = j["col_actions"].size();
  ASSERT_EQ(j["q"].size(), rows);
  ASSERT_EQ(j["q"][0].size(), cols);
  ASSERT_EQ(j["q"][0][0].size(), 2u);
  ASSERT_EQ(j["greedy"].size(), 2u);
  double sum = 0;
  for (auto& x : j["greedy"][0]) sum += x.get<double>();
  EXPECT_NEAR(sum, 1, 1e-12);
  EXPECT_TRUE(j["nash_conv"]["total"].is_number());
  // The config line is for people: decimals, not the checkpoint's hex floats.
  const std::string config = j["config"];
  EXPECT_EQ(config.find("0x"), std::string::npos) << config;
  EXPECT_NE(config.find(" q_init=0 "), std::string::npos) << config;
  EXPECT_NE(config.find(" exploit_prob=0.5 "), std::string::npos) << config;
  EXPECT_NE(read_file(d / "stdout").find("nashq: 20000 steps"), std::string::npos);
  fs::remove_all(d);
}

TEST(TrainCommand, BadOptionsExitWithCode2AndNameTheOption) {
  auto d = fresh_dir("bad");
  auto err = (d / "err").string();
  EXPECT_EQ(sh(kBin + " train paper-1 --steps 10 --exploit-prob 2 2> " + err), 2);
  EXPECT_NE(read_file(err).find("--exploit-prob"), std::string::npos) << read_file(err);
  EXPECT_EQ(sh(kBin + " train paper-1 --steps 1e3x 2> " + err), 2);
  EXPECT_NE(read_file(err).find("--steps"), std::string::npos) << read_file(err);
  EXPECT_EQ(sh(kBin + " train paper-1 --algo nash 2> " + err), 2);
  EXPECT_NE(read_file(err).find("--algo"), std::string::npos) << read_file(err);
  EXPECT_EQ(sh(kBin + " train paper-1 --steps 10 --resume " + d.string() + " 2> " + err), 2);
  EXPECT_NE(read_file(err).find("checkpoint"), std::string::npos) << read_file(err);
  fs::remove_all(d);
}

TEST(TrainCommand, KilledAndResumedRunEndsWithTheSameFiles) {
  auto whole = fresh_dir("whole"), cut = fresh_dir("cut");
  const std::string opts = " train hu-wellman-gg1 --steps 200000 --exploit-prob 0.5 --seed 3 --quiet";
  ASSERT_EQ(sh(kBin + opts + " --out " + whole.string() + " > /dev/null"), 0);
  // Start the same run with checkpoints, kill it hard once a checkpoint exists.
  const std::string ck = (cut / "checkpoint.ckpt").string();
  const std::string script =
      "(" + kBin + opts + " --checkpoint-every 40000 --out " + cut.string() +
      " > /dev/null & pid=$!; while kill -0 $pid 2>/dev/null && [ ! -f " + ck +
      " ]; do sleep 0.002; done; kill -9 $pid 2>/dev/null; wait $pid 2>/dev/null; true)";
  sh(script);
  if (fs::exists(cut / "summary.json")) GTEST_SKIP() << "the run finished before it could be interrupted";
  ASSERT_TRUE(fs::exists(ck));
  ASSERT_EQ(sh(kBin + opts + " --checkpoint-every 40000 --resume " + cut.string() + " > /dev/null"), 0);
  for (auto f : {"episodes.csv", "checkpoints.csv", "summary.json", "q.json"})
    EXPECT_EQ(read_file(whole / f), read_file(cut / f)) << f;
  EXPECT_FALSE(fs::exists(ck));  // removed once the run is complete
  fs::remove_all(whole);
  fs::remove_all(cut);
}

TEST(ExperimentCommand, CsvIsByteIdenticalWithOneAndTwoJobs) {
  auto one = fresh_dir("jobs1"), two = fresh_dir("jobs2");
  const std::string opts =
      " experiment compare hu-wellman-gg1 --algos nashq,iql,wolf --seeds 3 --steps 3000 --quiet --out ";
  ASSERT_EQ(sh(kBin + opts + one.string() + " --jobs 1 > /dev/null 2>&1"), 0);
  ASSERT_EQ(sh(kBin + opts + two.string() + " --jobs 2 > /dev/null 2>&1"), 0);
  for (auto f : {"compare_runs.csv", "compare_summary.csv", "compare_curves.csv"}) {
    ASSERT_TRUE(fs::exists(one / f)) << f;
    EXPECT_EQ(read_file(one / f), read_file(two / f)) << f;
  }
  fs::remove_all(one);
  fs::remove_all(two);
}

}  // namespace
}  // namespace nashgrid
