// The viewer's data and documents: every embedded state is the game's, the play the page
// follows from the start is the equilibrium path the analysis computes, each embedded Q table
// is the exact stage table, episodes survive a round trip through their file, steps are
// marked (collisions, contests) as the rules say, and the page and the exports reach for
// nothing outside themselves.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "nashgrid/analysis/nash_value_iteration.h"
#include "nashgrid/analysis/stage_table.h"
#include "nashgrid/core/atomic_file.h"
#include "nashgrid/game/compile.h"
#include "nashgrid/game/environment.h"
#include "nashgrid/scenario/builtin.h"
#include "nashgrid/scenario/loader.h"
#include "nashgrid/viewer/animation.h"
#include "nashgrid/viewer/page.h"
#include "nashgrid/viewer/view_data.h"

namespace nashgrid {
namespace {

using json = nlohmann::ordered_json;

struct Solved {
  Scenario sc;
  StochasticGame g;
  Certificate cert;
  explicit Solved(Scenario s) : sc(std::move(s)), g(compile(sc)), cert(g) {
    NashValueIterationOptions vo;
    vo.selection = SelectionRule::parse("first:0");
    NashValueIterationResult vi = nash_value_iteration(g, vo);
    cert = certify(g, vi.policy);
  }
};

std::vector<int> cells_of(const json& d, int local) {
  const int n = static_cast<int>(d["robots"].size());
  std::vector<int> out;
  for (int p = 0; p < n; ++p) out.push_back(d["states"]["pos"][local * n + p].get<int>());
  return out;
}

const char* kCorridor = R"(
name: corridor
topology:
  type: square
  map: |
    a b c
robots:
  - {start: a, goals: c}
  - {start: c, goals: a}
rules: {stay_action: true}
)";

TEST(ViewData, BuiltinsCarryTheGameThePathAndTheExactTables) {
  for (const auto& name : builtin_scenario_names()) {
    SCOPED_TRACE(name);
    // Four robots (room-4, 28,016 states, 2.6 million joint actions) take about a minute to
    // analyze: not in a unit test.
    if (load_scenario(name).num_robots() > 3) continue;
    Solved s(load_scenario(name));
    ViewInput in;
    in.scenario = &s.sc;
    in.game = &s.g;
    in.certificate = &s.cert;
    in.rule = "first:0";
    json d = view_data(in);
    const int n = s.g.num_players();
    ASSERT_TRUE(d["embedded"]["all"].get<bool>());
    ASSERT_EQ(d["states"]["term"].size(), static_cast<std::size_t>(s.g.num_states()));
    for (StateId st = 0; st < s.g.num_states(); ++st) {
      auto want = s.g.positions(st);
      EXPECT_EQ(cells_of(d, st), std::vector<int>(want.begin(), want.end()));
      EXPECT_EQ(d["states"]["term"][st].get<int>(), s.g.is_terminal(st) ? 1 : 0);
    }
    // Follow the page's play from the start as viewer.js does; compare with the analysis.
    auto path = equilibrium_path(s.g, s.cert.policy, s.g.start_state());
    int local = d["start"].get<int>();
    std::vector<StateId> followed{local};
    for (std::size_t k = 0; k + 1 < path.size(); ++k) {
      const json& play = d["play"][local];
      ASSERT_FALSE(play.is_null());
      const json& set = d["sets"][play[0].get<int>()];
      EXPECT_EQ(set["j"].get<int>(), path[k].joint);
      local = set["o"][play[1].get<int>()][0].get<int>();
      followed.push_back(local);
    }
    ASSERT_EQ(followed.size(), path.size());
    for (std::size_t k = 0; k < path.size(); ++k) EXPECT_EQ(followed[k], path[k].state);
    // Q tables: the exact stage table, one chosen equilibrium each.
    for (const auto& [key, tab] : d["tables"].items()) {
      StateId st = std::stoi(key);
      StageTable t = stage_table(s.g, s.cert, st);
      ASSERT_EQ(tab["q"].size(), t.q.size());
      for (std::size_t i = 0; i < t.q.size(); ++i)
        EXPECT_EQ(tab["q"][i].get<std::string>(), to_string(t.q[i]));
      int chosen = 0;
      for (const auto& e : tab["eq"]) chosen += e["c"].get<bool>() ? 1 : 0;
      EXPECT_EQ(chosen, 1);
      ASSERT_EQ(tab["v"].size(), static_cast<std::size_t>(n));
    }
    EXPECT_EQ(d["tables"].size(), static_cast<std::size_t>(s.g.num_states() - s.g.num_terminal_states()));
    // Probabilities of each outcome set sum to one.
    for (const auto& set : d["sets"]) {
      Rational sum = 0;
      for (const auto& o : set["o"]) sum += Rational(o[2].get<std::string>());
      EXPECT_EQ(sum, 1);
    }
    // The page is self-contained: nothing loaded from elsewhere.
    std::string page = view_page(s.sc, s.g, d);
    EXPECT_NE(page.find("class=\"ng-data\""), std::string::npos);
    EXPECT_NE(page.find("function Viewer(root)"), std::string::npos);
    for (const char* outside : {"src=\"", "href=\"http", "@import", "url(http", "<link", "fetch("})
      EXPECT_EQ(page.find(outside), std::string::npos) << outside;
  }
}

TEST(ViewData, BigMapsCarryWhatThePageReaches) {
  std::string map;
  for (int r = 0; r < 10; ++r) {
    for (int c = 0; c < 10; ++c) map += (c ? " " : "    ") + std::to_string(r * 10 + c);
    map += "\n";
  }
  std::string yaml = "name: open10\ntopology:\n  type: square\n  map: |\n" + map +
                     "robots:\n  - {start: '0', goals: '99'}\n  - {start: '9', goals: '90'}\n";
  Solved s(load_scenario_text(yaml, "open10.yaml"));
  ViewInput in;
  in.scenario = &s.sc;
  in.game = &s.g;
  in.certificate = &s.cert;
  in.extra_states = {*s.g.find_state_by_label("44,55")};
  ViewLimits lim;
  lim.max_states = 40;
  lim.max_tables = 5;
  json d = view_data(in, lim);
  EXPECT_FALSE(d["embedded"]["all"].get<bool>());
  const auto& ids = d["states"]["id"];
  EXPECT_LE(ids.size(), 40u);
  EXPECT_EQ(ids[d["start"].get<int>()].get<StateId>(), s.g.start_state());
  bool has_extra = false;
  for (std::size_t k = 0; k < ids.size(); ++k) {
    auto want = s.g.positions(ids[k].get<StateId>());
    EXPECT_EQ(cells_of(d, static_cast<int>(k)), std::vector<int>(want.begin(), want.end()));
    has_extra = has_extra || ids[k].get<StateId>() == in.extra_states[0];
  }
  EXPECT_TRUE(has_extra);
  EXPECT_EQ(d["tables"].size(), 5u);
  EXPECT_NE(d["embedded"]["note"].get<std::string>().find("carries"), std::string::npos);
}

TEST(EpisodeLog, RoundTripAndPreciseErrors) {
  Scenario sc = load_scenario("hu-wellman-gg2");  // barriers: random steps
  StochasticGame g = compile(sc);
  Environment env(g, 200);
  EpisodeLog log(g, 3, EpisodeLog::Keep::kLast, "test");
  std::vector<std::vector<EpisodeStep>> played;
  for (int e = 0; e < 5; ++e) {
    StateId s = env.reset(100 + e);
    played.emplace_back();
    for (;;) {
      std::vector<int> local(g.num_players());
      for (int p = 0; p < g.num_players(); ++p)
        local[p] = static_cast<int>(env.rng().uniform_int(static_cast<std::uint64_t>(g.num_actions(s, p))));
      int joint = g.joint_index(s, local);
      StepResult r = env.step(joint);
      log.step(s, joint, r.outcome);
      played.back().push_back({s, joint, r.outcome});
      EXPECT_EQ(g.transitions(s, joint)[r.outcome].next, r.next);
      s = r.next;
      if (r.terminated || r.truncated) {
        log.end_episode(r.truncated);
        break;
      }
    }
  }
  EXPECT_EQ(log.recorded(), 3);
  auto dir = std::filesystem::temp_directory_path() / ("nashgrid-viewer-test-" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  write_file_atomically(dir / "e.jsonl", log.jsonl("hu-wellman-gg2"));
  auto back = read_episodes(g, dir / "e.jsonl");
  ASSERT_EQ(back.size(), 3u);
  for (int k = 0; k < 3; ++k) {
    EXPECT_EQ(back[k].episode, k + 2);
    ASSERT_EQ(back[k].steps.size(), played[k + 2].size());
    for (std::size_t i = 0; i < back[k].steps.size(); ++i) {
      EXPECT_EQ(back[k].steps[i].state, played[k + 2][i].state);
      EXPECT_EQ(back[k].steps[i].joint, played[k + 2][i].joint);
      EXPECT_EQ(back[k].steps[i].outcome, played[k + 2][i].outcome);
    }
  }
  // A step that leads elsewhere than the file says is refused, naming line and field.
  std::string text = read_file(dir / "e.jsonl");
  auto second = text.find('\n') + 1;
  auto at = text.find("\"outcome\":0", second);
  if (at != std::string::npos) {
    std::string bad = text;
    bad.replace(at, 11, "\"outcome\":7");
    write_file_atomically(dir / "bad.jsonl", bad);
    try {
      read_episodes(g, dir / "bad.jsonl");
      ADD_FAILURE() << "expected an error";
    } catch (const InputError& e) {
      EXPECT_EQ(e.where().line, 2);
      EXPECT_NE(e.where().field.find(".outcome"), std::string::npos);
    }
  }
  write_file_atomically(dir / "junk.jsonl", "{\"start\": [\"nowhere\", \"x\"], \"steps\": []}\n");
  EXPECT_THROW(read_episodes(g, dir / "junk.jsonl"), InputError);
  std::filesystem::remove_all(dir);
}

TEST(StepMarks, CollisionsAndContests) {
  Scenario sc = load_scenario_text(kCorridor, "corridor.yaml");
  StochasticGame g = compile(sc);
  StateId s = *g.find_state_by_label("a,c");
  // Both step into b: both bounce.
  std::vector<int> local(2);
  for (int p = 0; p < 2; ++p) {
    auto legal = g.legal_actions(s, p);
    for (std::size_t i = 0; i < legal.size(); ++i)
      if (g.action_names()[legal[i]] == (p == 0 ? "Right" : "Left")) local[p] = static_cast<int>(i);
  }
  StepMarks m = step_marks(sc, g, s, g.joint_index(s, local), 0);
  EXPECT_TRUE(m.bounced[0]);
  EXPECT_TRUE(m.bounced[1]);
  EXPECT_FALSE(m.contest);
  EXPECT_EQ(m.next, (std::vector<int>{*sc.topology.find_cell("a"), *sc.topology.find_cell("c")}));

  Scenario p2 = load_scenario("paper-2");
  StochasticGame g2 = compile(p2);
  StateId t = *g2.find_state_by_label("5,6");
  std::vector<int> both(2);
  for (int p = 0; p < 2; ++p) {
    auto legal = g2.legal_actions(t, p);
    for (std::size_t i = 0; i < legal.size(); ++i)
      if (g2.action_names()[legal[i]] == (p == 0 ? "NE" : "NW")) both[p] = static_cast<int>(i);
  }
  StepMarks c = step_marks(p2, g2, t, g2.joint_index(t, both), 0);
  EXPECT_TRUE(c.contest);
  EXPECT_EQ(c.outcomes, 3);
}

TEST(Exports, AnimatedSvgAndStripFollowThePath) {
  Solved s(load_scenario("paper-1"));
  RecordedEpisode e;
  e.start = s.g.start_state();
  for (const auto& st : equilibrium_path(s.g, s.cert.policy, e.start))
    if (st.joint >= 0) e.steps.push_back({st.state, st.joint, 0});
  ASSERT_FALSE(e.steps.empty());
  std::string svg = animated_svg(s.sc, s.g, e, 0.5);
  EXPECT_EQ(svg.find("<script"), std::string::npos);
  std::size_t robots = 0;
  for (std::size_t at = svg.find("<animateTransform"); at != std::string::npos;
       at = svg.find("<animateTransform", at + 1))
    ++robots;
  EXPECT_EQ(robots, 2u);
  Scene strip = frame_strip(s.sc, s.g, e, 3);
  Scene one = frame_strip(s.sc, s.g, e, 1);
  EXPECT_GT(strip.width, 2.5 * one.width);
  std::string gp = gnuplot_scene_script(strip, "figure.png");
  EXPECT_NE(gp.find("set object"), std::string::npos);
  EXPECT_NE(gp.find("set output \"figure.png\""), std::string::npos);
}

}  // namespace
}  // namespace nashgrid
