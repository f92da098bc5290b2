// The analyze and sweep commands, run as a user runs them (through NASHGRID_BINARY): the
// JSON schema of the issue, exact values derived by hand, and exit code 2 on bad input.
#include <gtest/gtest.h>

#include <array>
#include <cstdio>
#include <nlohmann/json.hpp>
#include <string>

#include "nashgrid/cli/test_command.h"
#include "nashgrid/core/rational.h"

namespace nashgrid {
namespace {

using CommandResult = test::CommandRun;
CommandResult run(const std::string& args) { return test::run_nashgrid(args); }

Rational exact(const nlohmann::json& j) { return *parse_rational(j.get<std::string>()); }

TEST(AnalyzeCommand, ExactJsonSchemaAndHandDerivedValuesOnPaper1) {
  CommandResult r = run("analyze paper-1 --format json --exact");
  ASSERT_EQ(r.code, 0) << r.out;
  auto j = nlohmann::json::parse(r.out);
  // Robot 1 goes from voxel 8 (x1 y1 z1) to voxel 1 (x0 y0 z0): 3 moves; robot 2 likewise,
  // without meeting on a shortest path. The reward comes with the 3rd move, so each gets
  // 100 * (99/100)^2 = 9801/100.
  ASSERT_EQ(j["start_values"].size(), 2u);
  EXPECT_EQ(exact(j["start_values"][0]), Rational(9801, 100));
  EXPECT_EQ(exact(j["start_values"][1]), Rational(9801, 100));
  EXPECT_DOUBLE_EQ(j["start_values_decimal"][0].get<double>(), 98.01);
  ASSERT_EQ(j["states"].size(), 1u);
  const auto& s = j["states"][0];
  EXPECT_EQ(s["state"], "8,5");
  for (const char* key :
       {"values", "row_actions", "col_actions", "q", "q_decimal", "equilibria", "certified"})
    EXPECT_TRUE(s.contains(key)) << key;
  EXPECT_TRUE(s["certified"].get<bool>());
  const auto rows = s["row_actions"].size(), cols = s["col_actions"].size();
  ASSERT_EQ(rows, 3u);
  ASSERT_EQ(cols, 3u);
  ASSERT_EQ(s["q"].size(), rows);
  for (std::size_t r0 = 0; r0 < rows; ++r0) {
    ASSERT_EQ(s["q"][r0].size(), cols);
    for (std::size_t c = 0; c < cols; ++c) {
      ASSERT_EQ(s["q"][r0][c].size(), 2u);
      EXPECT_NEAR(exact(s["q"][r0][c][0]).get_d(), s["q_decimal"][r0][c][0].get<double>(), 1e-12);
    }
  }
  // The collision cells: robot 1 Left (to 7) against robot 2 Forth (to 7): both bounce back,
  // -1 now and the start again one step later: -1 + 99/100 * 9801/100 = 960299/10000.
  std::size_t left = 0, forth = 0;
  for (std::size_t k = 0; k < rows; ++k)
    if (s["row_actions"][k] == "Left") left = k;
  for (std::size_t k = 0; k < cols; ++k)
    if (s["col_actions"][k] == "Forth") forth = k;
  EXPECT_EQ(exact(s["q"][left][forth][0]), Rational(960299, 10000));
  // Every listed stage equilibrium is a probability profile, and one is marked chosen.
  int chosen = 0;
  for (const auto& e : s["equilibria"]) {
    for (const auto& st : e["strategies"]) {
      Rational sum = 0;
      for (const auto& x : st) sum += exact(x);
      EXPECT_EQ(sum, 1);
    }
    chosen += e["chosen"].get<bool>() ? 1 : 0;
  }
  EXPECT_EQ(chosen, 1);
  EXPECT_EQ(j["certificate"]["status"], "exact");
}

TEST(AnalyzeCommand, ContestStateOfPaper2) {
  CommandResult r = run("analyze paper-2 --state 5,6 --format json --exact");
  ASSERT_EQ(r.code, 0) << r.out;
  auto j = nlohmann::json::parse(r.out);
  // In (5,6) both try the goal: each arrives w.p. p = 1/3 (100 to it, 50 to the other), else
  // (1/3) both stay: A = 100/3 + 50/3 + 1/3 * 99/100 * A  =>  A * 67/100 = 50  =>  A = 5000/67.
  const auto& s = j["states"][0];
  EXPECT_EQ(exact(s["values"][0]), Rational(5000, 67));
  EXPECT_EQ(exact(s["values"][1]), Rational(5000, 67));
  EXPECT_TRUE(s["certified"].get<bool>());
}

TEST(AnalyzeCommand, PlainJsonHasNumbersAndTheLowerFloorMixedEquilibrium) {
  CommandResult r = run("analyze paper-1 --state 4,1 --format json");
  ASSERT_EQ(r.code, 0) << r.out;
  auto j = nlohmann::json::parse(r.out);
  EXPECT_TRUE(j["start_values"][0].is_number());
  const auto& s = j["states"][0];
  ASSERT_TRUE(s.contains("repeated_state_equilibria"));
  // Lower floor (robot 1 at 4, robot 2 at 1), both mixing 1/2-1/2 between their two ways:
  // apart (prob 1/2) both arrive next move, 99; together (1/2) they collide, -1 and repeat:
  // v = 1/2 * 99 + 1/2 (-1 + 99/100 v)  =>  v (1 - 99/200) = 49  =>  v = 9800/101.
  bool found = false;
  for (const auto& e : s["repeated_state_equilibria"])
    if (std::abs(e["values"][0].get<double>() - 9800.0 / 101) < 1e-9) found = e["certificate"] == "exact";
  EXPECT_TRUE(found) << s["repeated_state_equilibria"].dump();
}

TEST(AnalyzeCommand, ComparePaperListsDifferences) {
  CommandResult r = run("analyze paper-1 --compare-paper --format json");
  ASSERT_EQ(r.code, 0) << r.out;
  auto j = nlohmann::json::parse(r.out);
  ASSERT_TRUE(j.contains("compare_paper"));
  bool any = false;
  for (const auto& c : j["compare_paper"]) {
    for (const char* key : {"what", "state", "ours", "published", "differs", "reason"})
      ASSERT_TRUE(c.contains(key));
    if (c["state"] == "8,5" && c["ours"] == "9801/100 (98.01)" && c["differs"].get<bool>()) any = true;
  }
  EXPECT_TRUE(any);
}

TEST(AnalyzeCommand, ComparePaperSaysEachReasonOnce) {
  // Text: one block per reason. JSON: the findings partition the rows of compare_paper.
  CommandResult t = run("analyze paper-1 --compare-paper");
  ASSERT_EQ(t.code, 0) << t.out;
  const std::string reason = "one discount step too many";
  const auto first = t.out.find(reason);
  ASSERT_NE(first, std::string::npos) << t.out;
  EXPECT_EQ(t.out.find(reason, first + 1), std::string::npos) << t.out;
  CommandResult r = run("analyze paper-1 --compare-paper --format json");
  ASSERT_EQ(r.code, 0) << r.out;
  auto j = nlohmann::json::parse(r.out);
  const auto& rows = j["compare_paper"];
  std::vector<int> seen(rows.size(), 0);
  for (const auto& f : j["compare_paper_findings"])
    for (const auto& k : f["entries"]) {
      ++seen.at(k.get<std::size_t>());
      EXPECT_EQ(rows[k.get<std::size_t>()]["reason"], f["reason"]);
      EXPECT_EQ(rows[k.get<std::size_t>()]["differs"], f["differs"]);
    }
  for (int c : seen) EXPECT_EQ(c, 1);
}

TEST(AnalyzeCommand, ComparePaperShowsRobot2sComputedQThresholdBesideThePublishedOne) {
  // Robot 2's condition with (NE, N) held at (5,4) changes sign at q = 1/101 (see
  // PlayConditionOfTheQContestIsOneOver101 below); the row gives it beside the published bound
  // and, where they differ, robot 2's exact value and deviation gain at the published bound.
  CommandResult r = run("analyze paper-2 --compare-paper --format json");
  ASSERT_EQ(r.code, 0) << r.out;
  auto j = nlohmann::json::parse(r.out);
  int rows = 0;
  for (const auto& c : j["compare_paper"]) {
    const std::string what = c["what"];
    if (what.find("held]") == std::string::npos || what.find("robot 2") == std::string::npos) continue;
    ++rows;
    EXPECT_EQ(c["state"], "5,4");
    EXPECT_NE(c["ours"].get<std::string>().find("q >= 1/101"), std::string::npos) << c.dump();
    EXPECT_NE(c["ours"].get<std::string>().find("robot 2"), std::string::npos) << c.dump();
    EXPECT_FALSE(c["reason"].get<std::string>().empty());
    if (c["differs"].get<bool>()) {
      EXPECT_NE(c["reason"].get<std::string>().find("value is"), std::string::npos) << c.dump();
    }
  }
  EXPECT_EQ(rows, 1);
}

TEST(SweepCommand, ReportsTheRepeatedStateEquilibriumOfSmallQAt54) {
  // At (5,4) with its own value as the unknown, (NE, NW) -- robot 1 takes the goal, robot 2
  // steps aside -- is worth (100, 50); robot 2's N instead pays 100 q + (1 - q) 99/100 * 50,
  // more than 50 iff q > 1/101. So (NE, NW) is in the set below 1/101 and leaves it there.
  CommandResult r = run("sweep paper-2 --param q=0.001:0.051:0.01 --state 5,4 --format json");
  ASSERT_EQ(r.code, 0) << r.out;
  auto j = nlohmann::json::parse(r.out);
  const auto& first = j["points"][0]["equilibria"][0]["repeated_state_equilibria"];
  bool ne_nw = false;
  for (const auto& e : first) ne_nw = ne_nw || e.get<std::string>().rfind("(NE, NW) worth 100, 50", 0) == 0;
  EXPECT_TRUE(ne_nw) << first.dump();
  bool at = false;
  for (const auto& t : j["repeated_set_thresholds"]) {
    bool gone = false;
    for (const auto& v : t["vanished"]) gone = gone || v == "(NE, NW)";
    at = at || (gone && t["exact"] == "1/101");
  }
  EXPECT_TRUE(at) << j["repeated_set_thresholds"].dump();
}

TEST(SweepCommand, FindsThePThresholdOfPaper2Exactly) {
  // (NE, NW) in (5,6) is an equilibrium iff its value R = 150 p / (1 - 99/100 (1 - 2p)) is at
  // least 50 (what moving aside pays): 150 p >= 1/2 + 99 p  <=>  p >= 1/102.
  CommandResult r = run("sweep paper-2 --param p=0.005:0.05:0.005 --state 5,6 --format json");
  ASSERT_EQ(r.code, 0) << r.out;
  auto j = nlohmann::json::parse(r.out);
  ASSERT_EQ(j["points"].size(), 10u);
  for (const auto& p : j["points"]) {
    EXPECT_TRUE(p.contains("value"));
    EXPECT_EQ(p["start_values"].size(), 2u);
    EXPECT_EQ(p["equilibria"].size(), 1u);
  }
  ASSERT_EQ(j["thresholds"].size(), 1u);
  const auto& t = j["thresholds"][0];
  EXPECT_EQ(t["param"], "p");
  EXPECT_EQ(t["exact"], "1/102");
  EXPECT_NEAR(t["value"].get<double>(), 1.0 / 102, 1e-12);
  EXPECT_EQ(t["state"], "5,6");
  EXPECT_TRUE(t["change"].is_string());
}

TEST(SweepCommand, BadInputExitsWithCode2) {
  for (const char* args : {"analyze paper-1 --state 9,9", "analyze paper-1 --selection nonsense",
                           "sweep paper-2 --param p=1/10:0:1/100", "sweep paper-2 --param zz=0:1:1/10",
                           "sweep paper-2 --param p=0:1/10", "sweep paper-2 --param p=0:1/10:0",
                           "sweep paper-2 --param p=1/100:1/10:1/100 --play 5,6=XX,NW"}) {
    CommandResult r = run(args);
    EXPECT_EQ(r.code, 2) << args << "\n" << r.out;
    EXPECT_NE(r.out.find("error"), std::string::npos) << args << "\n" << r.out;
  }
}

TEST(SweepCommand, PlayConditionOfTheQContestIsOneOver101) {
  // With (NE, N) held at (5,4) -- robot 2 in the centre tries the goal, robot 1 too -- robot
  // 2 reaches it w.p. q (100 to it), else both stay: B_2 = 100 q / (1 - 99/100 (1 - q)).
  // Robot 2's alternative pays 50 (robot 1 gets in), so it stops deviating when
  // 100 q >= 50 (1/100 + 99 q / 100)  <=>  101 q / 2 >= 1/2  <=>  q >= 1/101. Robot 1 would
  // need 50 q >= 50 (1/100 + 99 q / 100), i.e. q >= 1: never inside the range.
  CommandResult r = run("sweep paper-2 --param q=0.001:0.991:0.01 --state 5,4 --play 5,4=NE,N --format json");
  ASSERT_EQ(r.code, 0) << r.out;
  auto j = nlohmann::json::parse(r.out);
  ASSERT_EQ(j["play_thresholds"].size(), 1u) << j["play_thresholds"].dump();
  EXPECT_EQ(j["play_thresholds"][0]["player"], 2);
  EXPECT_EQ(j["play_thresholds"][0]["exact"], "1/101");
  EXPECT_TRUE(j["thresholds"].empty());
}

}  // namespace
}  // namespace nashgrid
