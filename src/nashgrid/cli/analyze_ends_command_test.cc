// `nashgrid analyze` on maps the built-ins do not cover (issue 9): every run ends; a rule
// without a fixed point is named with its states and the exit code is 3; --selection alone
// runs that rule only; the choice about the multi-rule search is printed.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cstdio>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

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
  // One sweep from zero values cannot be a fixed point, under any rule.
  CommandResult r = run("analyze " + room(4) + " --max-iterations 1 --no-search");
  EXPECT_EQ(r.code, 3) << r.out;
  EXPECT_NE(r.out.find("no fixed point within the budget of 1 sweeps"), std::string::npos) << r.out;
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

namespace nashgrid {
namespace {

std::string soak(int k) {
  return std::string(NASHGRID_SOURCE_DIR) + "/tests/data/scenarios/soak-" + std::to_string(k) + ".yaml";
}

// Rooms where the default rule first:0 reaches no fixed point (random rooms of the soak test,
// and issue 9's open 5x5 room): without --selection, analyze goes on to the next rules and
// analyzes the first one that reaches a certified fixed point.
TEST(AnalyzeEnds, DefaultRuleWithoutFixedPointFallsBackToACertifiedRule) {
  const std::vector<std::string> maps = {room(5), soak(4), soak(11), soak(14),
                                         soak(19) + " --set g=0.125 --set discount=99/100"};
  for (const auto& map : maps) {
    SCOPED_TRACE(map);
    // The default rule alone has no fixed point here (else this test would test nothing).
    CommandResult alone = run("analyze " + map + " --selection first:0 --quiet --format json", false);
    ASSERT_EQ(alone.code, 3) << alone.out;
    const auto first = nlohmann::json::parse(alone.out);
    CommandResult r = run("analyze " + map + " --quiet --format json --exact", false);
    ASSERT_EQ(r.code, 0) << r.out;
    const auto j = nlohmann::json::parse(r.out);
    const std::string chosen = j["selection"].get<std::string>();
    EXPECT_NE(chosen, "first:0");
    EXPECT_TRUE(j["converged"].get<bool>());
    const std::string status = j["certificate"]["status"].get<std::string>();
    EXPECT_TRUE(status == "exact" || status == "approximate") << status;
    ASSERT_TRUE(j.contains("selection_fallback")) << r.out.substr(0, 400);
    const auto& fb = j["selection_fallback"];
    EXPECT_EQ(fb["rule"].get<std::string>(), "first:0");
    EXPECT_EQ(fb["outcome"], first["not_converged"]);
    EXPECT_TRUE(fb["found"].get<bool>());
    const auto& tried = fb["tried"];
    const auto at = std::find(tried.begin(), tried.end(), chosen);
    ASSERT_NE(at, tried.end()) << tried.dump();
    // Every rule tried before the chosen one failed (analyzed alone, it ends with exit 3) or,
    // where the chosen one is exact, reached only an epsilon bound.
    for (auto it = tried.begin(); it != at; ++it) {
      CommandResult other =
          run("analyze " + map + " --quiet --format json --selection " + it->get<std::string>(), false);
      if (other.code == 3) continue;
      ASSERT_EQ(other.code, 0) << other.out;
      EXPECT_EQ(status, "exact") << *it;
      EXPECT_EQ(nlohmann::json::parse(other.out)["certificate"]["status"], "approximate") << *it;
    }
    // The chosen rule analyzed on its own: the same exact values and certificate.
    CommandResult own = run("analyze " + map + " --quiet --format json --exact --selection " + chosen, false);
    ASSERT_EQ(own.code, 0) << own.out;
    const auto o = nlohmann::json::parse(own.out);
    EXPECT_EQ(j["start_values"], o["start_values"]);
    EXPECT_EQ(j["certificate"], o["certificate"]);
    EXPECT_EQ(j["states"], o["states"]);
  }
}

TEST(AnalyzeEnds, FallbackIsSaidInTheText) {
  CommandResult r = run("analyze " + room(5) + " --quiet", false);
  ASSERT_EQ(r.code, 0) << r.out;
  EXPECT_NE(r.out.find("the default rule first:0 reached no fixed point"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("switch in"), std::string::npos) << r.out;  // its states are named
  EXPECT_NE(r.out.find("Nash value iteration, selection rule first:1 (converged"), std::string::npos)
      << r.out;
  // Rules with an exact certificate are preferred to those with an epsilon bound (welfare here).
  EXPECT_NE(r.out.find("; analyzed first:1 (the other rules are tried in turn, the first with an exact"),
            std::string::npos)
      << r.out;
  EXPECT_NE(r.out.find("certified: an exact"), std::string::npos) << r.out;
  EXPECT_EQ(r.out.find("NOT converged"), std::string::npos) << r.out;
}

TEST(AnalyzeEnds, NoRuleCertifiedExitsWith3AndNamesTheRulesTried) {
  // A budget of 1 sweep: no rule reaches a fixed point; all of them are tried on a small game.
  CommandResult r = run("analyze " + room(4) + " --max-iterations 1 --format json");
  EXPECT_EQ(r.code, 3) << r.out;
  EXPECT_NE(
      r.out.find("no selection rule reached a certified fixed point (tried first:0, welfare, maxmin, own:0"),
      std::string::npos)
      << r.out;
}

TEST(AnalyzeEnds, FallbackOnBigGamesIsBoundedAndSaysSo) {
  // 20,594 states, above the default search's limit: after first:0 at most two more rules.
  CommandResult r = run("analyze " + room(12) + " --max-iterations 1 --quiet --format json", false);
  EXPECT_EQ(r.code, 3) << r.out;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["selection"].get<std::string>(), "first:0");
  EXPECT_EQ(j["selection_fallback"]["tried"], nlohmann::json({"welfare", "maxmin"}));
  EXPECT_NE(j["selection_fallback"]["note"].get<std::string>().find("at most 2 more rules"),
            std::string::npos)
      << j["selection_fallback"].dump();
}

}  // namespace
}  // namespace nashgrid
