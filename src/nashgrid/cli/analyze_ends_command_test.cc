// `nashgrid analyze` on maps the built-ins do not cover (issue 9): every run ends; a rule
// without a fixed point is named with its states and the exit code is 3; --selection alone
// runs that rule only; the choice about the multi-rule search is printed.
#include <gtest/gtest.h>

#include <array>
#include <cstdio>
#include <nlohmann/json.hpp>
#include <string>

#include "nashgrid/cli/test_command.h"

namespace nashgrid {
namespace {

using CommandResult = test::CommandRun;
CommandResult run(const std::string& args, bool with_stderr = true) {
  return test::run_nashgrid(args, with_stderr ? test::Streams::kMerged : test::Streams::kStdoutOnly);
}

std::string room(int n) {
  return std::string(NASHGRID_SOURCE_DIR) + "/tests/data/scenarios/room-" + std::to_string(n) + "x" +
         std::to_string(n) + ".yaml";
}

TEST(AnalyzeEnds, OscillatingRuleExitsWith3AndNamesTheStates) {
  CommandResult r = run("analyze " + room(5) + " --selection first:0 --state x1y1,x4y0");
  EXPECT_EQ(r.code, 3) << r.out;
  EXPECT_NE(r.out.find("rule first:0: no stationary point after"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("x1y1,x4y0"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("exit code 3"), std::string::npos) << r.out;
}

TEST(AnalyzeEnds, SelectionAloneRunsOneRuleAndSaysSo) {
  CommandResult r = run("analyze " + room(4) + " --selection first:1 --format json", false);
  ASSERT_EQ(r.code, 0) << r.out;
  auto j = nlohmann::json::parse(r.out);
  EXPECT_TRUE(j["equilibria_found"].empty());
  EXPECT_NE(j["search"].get<std::string>().find("--selection first:1 alone"), std::string::npos);
  r = run("analyze " + room(4) + " --selection first:1 --search --format json", false);
  ASSERT_EQ(r.code, 0) << r.out;
  j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["equilibria_found"].size(), 2u) << j["equilibria_found"].dump();
  EXPECT_FALSE(j.contains("search"));
}

TEST(AnalyzeEnds, BudgetOverrideAndNoSearch) {
  CommandResult r = run("analyze " + room(4) + " --max-iterations 2 --no-search");
  EXPECT_EQ(r.code, 3) << r.out;
  EXPECT_NE(r.out.find("no fixed point within the budget of 2 sweeps"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("Selection-rule search: off (--no-search"), std::string::npos) << r.out;
}

}  // namespace
}  // namespace nashgrid

namespace nashgrid {
namespace {

TEST(AnalyzeEnds, SameBytesForEveryThreadCountAndMemoryRefusal) {
  // 20,594 states: level sweeps, several chunks per level.
  const std::string base = "analyze " + room(12) + " --selection first:1 --format json --exact";
  CommandResult one = run(base + " --threads 1", false);
  ASSERT_EQ(one.code, 0);
  for (const char* t : {" --threads 2", " --threads 3"}) {
    CommandResult r = run(base + t, false);
    EXPECT_EQ(r.code, 0);
    EXPECT_TRUE(r.out == one.out) << t;
  }
  CommandResult r = run("analyze " + room(12) + " --selection first:1 --max-memory 10M");
  EXPECT_EQ(r.code, 2) << r.out;
  EXPECT_NE(r.out.find("needs about"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("--max-memory"), std::string::npos) << r.out;
}

}  // namespace
}  // namespace nashgrid
