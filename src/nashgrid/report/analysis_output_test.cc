// The text and JSON renderings of an exact analysis with three robots: stage tables as one
// block per action of robot 1 (rows robot 2, columns robot 3), JSON joint actions named and
// q[joint][player] in the game's joint order, pure stage equilibria marked.
#include "nashgrid/report/analysis_output.h"

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "nashgrid/analysis/stage_table.h"
#include "nashgrid/game/compile.h"
#include "nashgrid/scenario/loader.h"

namespace nashgrid {
namespace {

// Three robots on a 2x3 room: small enough to solve in milliseconds.
const char* kThree =
    "topology:\n  type: square\n  map: |\n    a b c\n    d e f\n"
    "robots:\n  - {start: a, goals: f}\n  - {start: c, goals: d}\n  - {start: e, goals: b}\n";

struct Analysis {
  StochasticGame g;
  NashValueIterationResult vi;
  Certificate cert;
  AnalysisReport rep;
  explicit Analysis(const std::string& yaml)
      : g(compile(load_scenario_text(yaml, "three.yaml"))), vi(g), cert(g) {
    vi = nash_value_iteration(g, NashValueIterationOptions{});
    cert = certify(g, vi.policy);
    rep.scenario = "three";
    rep.game = &g;
    rep.vi = &vi;
    rep.cert = &cert;
    rep.nc = nash_conv(g, vi.policy);
    rep.states = {g.start_state()};
    rep.selection = "first:0";
  }
};

// How many times " <mark>", one or more spaces and "|" occur in the text (a marked row of a
// stage table). By hand rather than with std::regex: GCC 12's -Wmaybe-uninitialized fires
// inside <regex> in the sanitizer build (-Werror).
std::size_t marked_rows(const std::string& text, char mark) {
  std::size_t k = 0;
  for (std::size_t i = 0; i + 3 < text.size(); ++i) {
    if (text[i] != ' ' || text[i + 1] != mark || text[i + 2] != ' ') continue;
    std::size_t j = i + 2;
    while (j < text.size() && text[j] == ' ') ++j;
    k += j < text.size() && text[j] == '|';
  }
  return k;
}

std::size_t count(const std::string& text, const std::string& part) {
  std::size_t k = 0;
  for (std::size_t at = text.find(part); at != std::string::npos; at = text.find(part, at + 1)) ++k;
  return k;
}

TEST(AnalysisOutput, ThreeRobotsTextHasOneBlockPerActionOfRobotOne) {
  Analysis a(kThree);
  ASSERT_TRUE(a.cert.certified());
  const StochasticGame& g = a.g;
  const StateId s = g.start_state();
  std::string text = analysis_text(a.rep);
  EXPECT_NE(text.find("one block per action of robot 1 (rows robot 2, columns robot 3"), std::string::npos)
      << text;
  for (auto act : g.legal_actions(s, 0))
    EXPECT_EQ(count(text, "  robot 1 " + g.action_names()[act] + ":\n"), 1u) << text;
  // Every joint action's entry once; the chosen pure equilibrium marked # exactly once.
  StageTable t = stage_table(g, a.cert, s);
  EXPECT_EQ(marked_rows(text, '#'), 1u) << text;
  int pure = 0;
  for (const auto& e : t.equilibria) {
    bool is_pure = true;
    for (const auto& st : e.strategies)
      for (const auto& x : st) is_pure = is_pure && (x == 0 || x == 1);
    pure += is_pure ? 1 : 0;
  }
  EXPECT_EQ(marked_rows(text, '*') + 1, static_cast<std::size_t>(pure)) << text;
  EXPECT_NE(text.find("Equilibrium path: " + g.state_label(s)), std::string::npos);
}

TEST(AnalysisOutput, ThreeRobotsJsonNamesJointActionsAndQByJointThenPlayer) {
  Analysis a(kThree);
  const StochasticGame& g = a.g;
  const StateId s = g.start_state();
  auto j = nlohmann::json::parse(analysis_json(a.rep, true));
  const auto& st = j["states"][0];
  ASSERT_EQ(st["joint_actions"].size(), static_cast<std::size_t>(g.num_joint_actions(s)));
  ASSERT_EQ(st["q"].size(), st["joint_actions"].size());
  StageTable t = stage_table(g, a.cert, s);
  for (int k = 0; k < g.num_joint_actions(s); ++k) {
    auto local = g.local_actions(s, k);
    for (int p = 0; p < 3; ++p) {
      EXPECT_EQ(st["joint_actions"][k][p].get<std::string>(),
                g.action_names()[g.legal_actions(s, p)[local[p]]]);
      EXPECT_EQ(st["q"][k][p].get<std::string>(), to_string(t.q[static_cast<std::size_t>(k) * 3 + p]));
    }
  }
  EXPECT_EQ(st["actions"].size(), 3u);
  EXPECT_EQ(j["certificate"]["status"], "exact");
  EXPECT_EQ(j["start_values"].size(), 3u);
}

}  // namespace
}  // namespace nashgrid
