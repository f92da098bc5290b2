// Tests of compile(): the built-in scenarios compile to the games the paper and Hu & Wellman
// describe. Expected values are derived by hand in the comments, never copied from tables.
#include "nashgrid/game/compile.h"

#include <gtest/gtest.h>

#include <set>

#include "nashgrid/core/error.h"
#include "nashgrid/scenario/builtin.h"
#include "nashgrid/scenario/loader.h"

namespace nashgrid {
namespace {

int action(const StochasticGame& g, const std::string& name) {
  const auto& names = g.action_names();
  auto it = std::find(names.begin(), names.end(), name);
  EXPECT_NE(it, names.end()) << name;
  return static_cast<int>(it - names.begin());
}

std::vector<std::string> legal_names(const StochasticGame& g, StateId s, int player) {
  std::vector<std::string> out;
  for (auto a : g.legal_actions(s, player)) out.push_back(g.action_names()[a]);
  return out;
}

StateId state(const StochasticGame& g, const std::string& label) {
  auto s = g.find_state_by_label(label);
  EXPECT_TRUE(s.has_value()) << label;
  return s.value_or(0);
}

// The joint index of named actions in state s.
int joint(const StochasticGame& g, StateId s, const std::vector<std::string>& names) {
  std::vector<int> local;
  for (int p = 0; p < g.num_players(); ++p) {
    auto legal = g.legal_actions(s, p);
    int a = action(g, names[p]);
    auto it = std::find(legal.begin(), legal.end(), a);
    EXPECT_NE(it, legal.end()) << names[p] << " is not legal for player " << p + 1 << " in "
                               << g.state_label(s);
    local.push_back(static_cast<int>(it - legal.begin()));
  }
  return g.joint_index(s, local);
}

struct Out {
  std::string next;
  Rational prob;
  std::vector<Rational> rewards;
};
std::vector<Out> outcomes(const StochasticGame& g, StateId s, int j) {
  std::vector<Out> out;
  for (const auto& t : g.transitions(s, j)) {
    const auto& k = g.outcome_kind(t.kind);
    out.push_back({g.state_label(t.next), k.prob_exact, k.reward_exact});
  }
  std::sort(out.begin(), out.end(), [](const Out& a, const Out& b) { return a.next < b.next; });
  return out;
}

TEST(CompilePaper1, LabelsActionsAndStart) {
  auto g = compile(load_scenario("paper-1"));
  EXPECT_EQ(g.num_players(), 2);
  EXPECT_EQ(g.cell_labels(), (std::vector<std::string>{"1", "2", "3", "4", "5", "6", "7", "8"}));
  EXPECT_EQ(g.action_names(), (std::vector<std::string>{"Up", "Down", "Left", "Right", "Forth", "Back"}));
  EXPECT_EQ(g.state_label(g.start_state()), "8,5");
  EXPECT_EQ(g.discount_exact(), Rational(99, 100));
  // 8 cells, 2 robots: 64 pairs minus the 6 same-cell pairs outside the goal cells 1 and 4.
  EXPECT_EQ(g.num_states(), 58);
}

TEST(CompilePaper1, StartStateMovesAndCollisions) {
  auto g = compile(load_scenario("paper-1"));
  StateId s = g.start_state();
  // Robot 1 at 8 = (x1, y1, z1): Left -> 7, Back -> 6, Down -> 4; Up, Right, Forth leave the map.
  EXPECT_EQ(legal_names(g, s, 0), (std::vector<std::string>{"Down", "Left", "Back"}));
  // Robot 2 at 5 = (x0, y0, z1): Right -> 6, Forth -> 7, Down -> 1.
  EXPECT_EQ(legal_names(g, s, 1), (std::vector<std::string>{"Down", "Right", "Forth"}));
  ASSERT_EQ(g.num_joint_actions(s), 9);
  int collisions = 0;
  for (int j = 0; j < 9; ++j) {
    auto out = outcomes(g, s, j);
    ASSERT_EQ(out.size(), 1u);
    EXPECT_EQ(out[0].prob, 1);
    if (out[0].next == "8,5") {
      // Only (Left, Forth) (both into 7) and (Back, Right) (both into 6) bounce; -1 each.
      ++collisions;
      auto a = g.local_actions(s, j);
      std::string pair = legal_names(g, s, 0)[a[0]] + "," + legal_names(g, s, 1)[a[1]];
      EXPECT_TRUE(pair == "Left,Forth" || pair == "Back,Right") << pair;
      EXPECT_EQ(out[0].rewards, (std::vector<Rational>{-1, -1}));
    } else {
      EXPECT_EQ(out[0].rewards, (std::vector<Rational>{0, 0}));
    }
  }
  EXPECT_EQ(collisions, 2);
  auto dd = outcomes(g, s, joint(g, s, {"Down", "Down"}));
  EXPECT_EQ(dd[0].next, "4,1");  // each lands on the other's goal: no one is paid, game goes on
  EXPECT_FALSE(g.is_terminal(state(g, "4,1")));
}

TEST(CompilePaper1, GoalsEndTheGameAndPayBoth) {
  auto g = compile(load_scenario("paper-1"));
  EXPECT_TRUE(g.is_terminal(state(g, "1,5")));
  EXPECT_TRUE(g.is_terminal(state(g, "2,4")));
  EXPECT_TRUE(g.is_terminal(state(g, "1,1")));  // a goal cell may hold both robots
  // From (3,2): robot 1 Back -> 1 (its goal), robot 2 Forth -> 4 (its goal): both get 100.
  StateId s = state(g, "3,2");
  auto out = outcomes(g, s, joint(g, s, {"Back", "Forth"}));
  ASSERT_EQ(out.size(), 1u);
  EXPECT_EQ(out[0].next, "1,4");
  EXPECT_EQ(out[0].rewards, (std::vector<Rational>{100, 100}));
  // From (3,2) with (Right, Left): robot 1 goes 3 -> 4 and robot 2 goes 2 -> 1, each into the
  // other's goal (no bounce, no pay), and the game goes on.
  out = outcomes(g, s, joint(g, s, {"Right", "Left"}));
  EXPECT_EQ(out[0].next, "4,1");
  EXPECT_EQ(out[0].rewards, (std::vector<Rational>{0, 0}));
}

// ---- Scenario II -------------------------------------------------------------------------

TEST(CompilePaper2, StartStateMovesAndCollisions) {
  auto g = compile(load_scenario("paper-2"));
  EXPECT_EQ(g.cell_labels(), (std::vector<std::string>{"1", "2", "3", "4", "5", "6", "7"}));
  EXPECT_EQ(g.action_names(), (std::vector<std::string>{"N", "S", "NE", "NW", "SE", "SW"}));
  // 7 hexagons, 2 robots, no cell shared (collide_in_goals): 49 - 7.
  EXPECT_EQ(g.num_states(), 42);
  StateId s = g.start_state();
  EXPECT_EQ(g.state_label(s), "2,3");
  // 2: N -> 5, NE -> 4, SE -> 1.  3: N -> 6, NW -> 4, SW -> 1.
  EXPECT_EQ(legal_names(g, s, 0), (std::vector<std::string>{"N", "NE", "SE"}));
  EXPECT_EQ(legal_names(g, s, 1), (std::vector<std::string>{"N", "NW", "SW"}));
  auto both_centre = outcomes(g, s, joint(g, s, {"NE", "NW"}));
  ASSERT_EQ(both_centre.size(), 1u);
  EXPECT_EQ(both_centre[0].next, "2,3");
  EXPECT_EQ(both_centre[0].rewards, (std::vector<Rational>{-1, -1}));
  auto both_bottom = outcomes(g, s, joint(g, s, {"SE", "SW"}));
  EXPECT_EQ(both_bottom[0].next, "2,3");
  auto apart = outcomes(g, s, joint(g, s, {"N", "N"}));
  EXPECT_EQ(apart[0].next, "5,6");
  EXPECT_EQ(apart[0].rewards, (std::vector<Rational>{0, 0}));
}

TEST(CompilePaper2, ContestsAtTheGoal) {
  auto g = compile(load_scenario("paper-2"));
  StateId s = state(g, "5,6");
  auto out = outcomes(g, s, joint(g, s, {"NE", "NW"}));
  ASSERT_EQ(out.size(), 3u);  // sorted by next state label
  EXPECT_EQ(out[0].next, "5,6");
  EXPECT_EQ(out[0].prob, Rational(1, 3));  // 1 - 2p
  EXPECT_EQ(out[0].rewards, (std::vector<Rational>{0, 0}));
  EXPECT_EQ(out[1].next, "5,7");
  EXPECT_EQ(out[1].prob, Rational(1, 3));
  EXPECT_EQ(out[1].rewards, (std::vector<Rational>{50, 100}));
  EXPECT_EQ(out[2].next, "7,6");
  EXPECT_EQ(out[2].rewards, (std::vector<Rational>{100, 50}));
  // Only robot 1 goes for the goal: it gets it, robot 2 (6 -> SW = 4) is paid 50.
  out = outcomes(g, s, joint(g, s, {"NE", "SW"}));
  ASSERT_EQ(out.size(), 1u);
  EXPECT_EQ(out[0].next, "7,4");
  EXPECT_EQ(out[0].rewards, (std::vector<Rational>{100, 50}));
  EXPECT_TRUE(g.is_terminal(state(g, "7,4")));
  // Centre robot 1 in (4,6), both go for the goal: q = 1/2 it gets there, else nothing moves.
  s = state(g, "4,6");
  out = outcomes(g, s, joint(g, s, {"N", "NW"}));
  ASSERT_EQ(out.size(), 2u);
  EXPECT_EQ(out[0].next, "4,6");
  EXPECT_EQ(out[0].prob, Rational(1, 2));
  EXPECT_EQ(out[0].rewards, (std::vector<Rational>{0, 0}));
  EXPECT_EQ(out[1].next, "7,6");
  EXPECT_EQ(out[1].rewards, (std::vector<Rational>{100, 50}));
  // No contest when the centre robot steps aside into 6 as robot 2 leaves it for the goal.
  out = outcomes(g, s, joint(g, s, {"NE", "NW"}));
  ASSERT_EQ(out.size(), 1u);
  EXPECT_EQ(out[0].next, "6,7");
  EXPECT_EQ(out[0].rewards, (std::vector<Rational>{50, 100}));
  // Mirror image: robot 2 in the centre.
  s = state(g, "5,4");
  out = outcomes(g, s, joint(g, s, {"NE", "N"}));
  ASSERT_EQ(out.size(), 2u);
  EXPECT_EQ(out[0].next, "5,4");
  EXPECT_EQ(out[1].next, "5,7");
  EXPECT_EQ(out[1].prob, Rational(1, 2));
  EXPECT_EQ(out[1].rewards, (std::vector<Rational>{50, 100}));
  for (const char* mirror : {"4,5", "6,4", "6,5"}) {
    s = state(g, mirror);
    int contested = 0;
    for (int j = 0; j < g.num_joint_actions(s); ++j) contested += g.transitions(s, j).size() > 1 ? 1 : 0;
    EXPECT_EQ(contested, 1) << mirror;
  }
}

TEST(CompilePaper2, SetChangesTheContestAndStillSumsToOne) {
  auto g = compile(load_scenario("paper-2", {{"p", Rational(1, 5)}, {"q", Rational(9, 10)}}));
  StateId s = state(g, "6,5");
  auto out = outcomes(g, s, joint(g, s, {"NW", "NE"}));
  ASSERT_EQ(out.size(), 3u);
  EXPECT_EQ(out[0].next, "6,5");
  EXPECT_EQ(out[0].prob, Rational(3, 5));  // 1 - 2/5
  s = state(g, "6,4");
  out = outcomes(g, s, joint(g, s, {"NW", "N"}));
  EXPECT_EQ(out[1].next, "6,7");
  EXPECT_EQ(out[1].prob, Rational(9, 10));
  // p = 1/2 leaves no chance to stay: that outcome disappears.
  g = compile(load_scenario("paper-2", {{"p", Rational(1, 2)}}));
  s = state(g, "5,6");
  EXPECT_EQ(outcomes(g, s, joint(g, s, {"NE", "NW"})).size(), 2u);
  EXPECT_THROW(load_scenario("paper-2", {{"p", Rational(2, 3)}}), InputError);
}

// ---- Hu and Wellman ----------------------------------------------------------------------

TEST(CompileHuWellman, GridGameOne) {
  auto g = compile(load_scenario("hu-wellman-gg1"));
  EXPECT_EQ(g.cell_labels(), (std::vector<std::string>{"0", "1", "2", "3", "4", "5", "6", "7", "8"}));
  EXPECT_EQ(g.action_names(), (std::vector<std::string>{"Up", "Down", "Left", "Right"}));
  EXPECT_EQ(g.num_states(), 81 - 7);  // two robots may share only the goal cells 6 and 8
  StateId s = g.start_state();
  EXPECT_EQ(g.state_label(s), "0,2");
  EXPECT_EQ(legal_names(g, s, 0), (std::vector<std::string>{"Up", "Right"}));
  EXPECT_EQ(legal_names(g, s, 1), (std::vector<std::string>{"Up", "Left"}));
  auto out = outcomes(g, s, joint(g, s, {"Right", "Left"}));  // both into 1
  EXPECT_EQ(out[0].next, "0,2");
  EXPECT_EQ(out[0].rewards, (std::vector<Rational>{-1, -1}));
  // (5,3) with (Up, Up): both reach their goals at once, both paid 100.
  s = state(g, "5,3");
  out = outcomes(g, s, joint(g, s, {"Up", "Up"}));
  EXPECT_EQ(out[0].next, "8,6");
  EXPECT_EQ(out[0].rewards, (std::vector<Rational>{100, 100}));
  // (5,7) with (Up, Right): both enter 8, robot 1's goal, which holds them both.
  s = state(g, "5,7");
  out = outcomes(g, s, joint(g, s, {"Up", "Right"}));
  EXPECT_EQ(out[0].next, "8,8");
  EXPECT_EQ(out[0].rewards, (std::vector<Rational>{100, 0}));
}

TEST(CompileHuWellman, GridGameTwoBarrier) {
  auto g = compile(load_scenario("hu-wellman-gg2"));
  StateId s = g.start_state();
  // Both move Up through their barriers; each fails independently with probability 1/2.
  auto out = outcomes(g, s, joint(g, s, {"Up", "Up"}));
  ASSERT_EQ(out.size(), 4u);
  const char* expected[] = {"0,2", "0,5", "3,2", "3,5"};
  for (int k = 0; k < 4; ++k) {
    EXPECT_EQ(out[k].next, expected[k]);
    EXPECT_EQ(out[k].prob, Rational(1, 4));
    EXPECT_EQ(out[k].rewards, (std::vector<Rational>{0, 0}));
  }
  out = outcomes(g, s, joint(g, s, {"Up", "Left"}));
  ASSERT_EQ(out.size(), 2u);
  EXPECT_EQ(out[0].next, "0,1");
  EXPECT_EQ(out[1].next, "3,1");
  EXPECT_EQ(out[1].prob, Rational(1, 2));
  // Moves that cross no barrier are deterministic.
  s = state(g, "3,5");
  for (int j = 0; j < g.num_joint_actions(s); ++j) EXPECT_EQ(g.transitions(s, j).size(), 1u);
  // (0,1) with (Up, Left): if robot 1 gets through, robot 2 follows it into 0; if robot 1's
  // move fails it stays in 0, and robot 2, moving into an occupied cell, bounces back (-1).
  s = state(g, "0,1");
  out = outcomes(g, s, joint(g, s, {"Up", "Left"}));
  ASSERT_EQ(out.size(), 2u);
  EXPECT_EQ(out[0].next, "0,1");
  EXPECT_EQ(out[0].prob, Rational(1, 2));
  EXPECT_EQ(out[0].rewards, (std::vector<Rational>{0, -1}));
  EXPECT_EQ(out[1].next, "3,0");
  EXPECT_EQ(out[1].rewards, (std::vector<Rational>{0, 0}));
  // Both enter the shared goal 7 from 6 and 8: no bounce, both paid.
  s = state(g, "6,8");
  out = outcomes(g, s, joint(g, s, {"Right", "Left"}));
  EXPECT_EQ(out[0].next, "7,7");
  EXPECT_EQ(out[0].rewards, (std::vector<Rational>{100, 100}));
}

TEST(CompileHuWellman, BarrierProbabilityFromTheCommandLine) {
  auto g = compile(load_scenario("hu-wellman-gg2", {{"b", 0}}));
  StateId s = g.start_state();
  auto out = outcomes(g, s, joint(g, s, {"Up", "Up"}));
  ASSERT_EQ(out.size(), 1u);
  EXPECT_EQ(out[0].next, "3,5");
  g = compile(load_scenario("hu-wellman-gg2", {{"b", Rational(1, 10)}}));
  out = outcomes(g, s, joint(g, s, {"Up", "Up"}));
  ASSERT_EQ(out.size(), 4u);
  EXPECT_EQ(out[0].prob, Rational(1, 100));   // both fail
  EXPECT_EQ(out[3].prob, Rational(81, 100));  // both pass
}

TEST(CompileBuiltins, ProbabilitiesSumToOneAfterSet) {
  const std::vector<std::pair<std::string, ParamOverrides>> cases = {
      {"paper-2", {{"p", Rational(1, 7)}}},
      {"paper-2", {{"p", 0}, {"q", 1}}},
      {"paper-2", {{"q", Rational(2, 9)}, {"discount", Rational(1, 2)}}},
      {"hu-wellman-gg2", {{"b", Rational(3, 7)}}},
      {"hu-wellman-gg2", {{"b", 1}}},
      {"paper-1", {{"discount", Rational(9, 10)}}},
  };
  for (const auto& [name, set] : cases) {
    auto g = compile(load_scenario(name, set));
    for (StateId s = 0; s < g.num_states(); ++s)
      for (int j = 0; j < g.num_joint_actions(s); ++j) {
        Rational total = 0;
        for (const auto& t : g.transitions(s, j)) {
          total += g.outcome_kind(t.kind).prob_exact;
          EXPECT_GT(g.outcome_kind(t.kind).prob_exact, 0);
        }
        EXPECT_EQ(total, 1) << name;
      }
  }
}

TEST(CompileBuiltins, EveryOutcomeListSumsToExactlyOne) {
  for (const auto& name : builtin_scenario_names()) {
    auto g = compile(load_scenario(name));
    for (StateId s = 0; s < g.num_states(); ++s)
      for (int j = 0; j < g.num_joint_actions(s); ++j) {
        Rational total = 0;
        for (const auto& t : g.transitions(s, j)) total += g.outcome_kind(t.kind).prob_exact;
        EXPECT_EQ(total, 1) << name << " state " << g.state_label(s) << " joint " << j;
      }
  }
}

}  // namespace
}  // namespace nashgrid
