// The movement and collision rules of compile(), case by case on small hand-drawn maps, and
// invariants that must hold in every reachable state of every built-in under random play.
#include <gtest/gtest.h>

#include <algorithm>
#include <set>

#include "nashgrid/core/error.h"
#include "nashgrid/core/random.h"
#include "nashgrid/game/compile.h"
#include "nashgrid/game/environment.h"
#include "nashgrid/scenario/builtin.h"
#include "nashgrid/scenario/loader.h"

namespace nashgrid {
namespace {

// A 1x4 corridor a b c d (three robots) with the given rules.
Scenario corridor(const std::string& rules, const std::string& robots = "") {
  std::string y =
      "topology:\n  type: square\n  map: |\n    a b c d\n    e f g h\n"
      "robots:\n" +
      (robots.empty()
           ? std::string("  - {start: a, goals: h}\n  - {start: b, goals: e}\n  - {start: c, goals: g}\n")
           : robots) +
      "rules: {" + rules + "}\n";
  return load_scenario_text(y, "corridor.yaml");
}

int cell(const Scenario& s, const std::string& label) { return *s.topology.find_cell(label); }

std::vector<int> cells(const Scenario& s, std::initializer_list<const char*> labels) {
  std::vector<int> out;
  for (const char* l : labels) out.push_back(cell(s, l));
  return out;
}

TEST(ResolveMoves, FollowingIntoAVacatedCellIsFine) {
  Scenario s = corridor("");
  // a -> b, b -> c, c -> d: each enters the cell its predecessor leaves.
  auto r = resolve_moves(s, cells(s, {"a", "b", "c"}), cells(s, {"b", "c", "d"}));
  EXPECT_EQ(r.next, cells(s, {"b", "c", "d"}));
  EXPECT_EQ(r.collided, (std::vector<bool>{false, false, false}));
}

TEST(ResolveMoves, BouncesPropagateDownAChain) {
  Scenario s = corridor("stay_action: true");
  // c stays; b runs into it and bounces; a then runs into b (back in its cell) and bounces.
  auto r = resolve_moves(s, cells(s, {"a", "b", "c"}), cells(s, {"b", "c", "c"}));
  EXPECT_EQ(r.next, cells(s, {"a", "b", "c"}));
  EXPECT_EQ(r.collided, (std::vector<bool>{true, true, false}));  // the robot that stayed is not charged
}

TEST(ResolveMoves, ThreeIntoOneAllBounce) {
  Scenario s = corridor("", "  - {start: e, goals: h}\n  - {start: b, goals: e}\n  - {start: g, goals: a}\n");
  // e -> f, b -> f, g -> f: all three bounce (not only the first two).
  auto r = resolve_moves(s, cells(s, {"e", "b", "g"}), cells(s, {"f", "f", "f"}));
  EXPECT_EQ(r.next, cells(s, {"e", "b", "g"}));
  EXPECT_EQ(r.collided, (std::vector<bool>{true, true, true}));
}

TEST(ResolveMoves, SwapPassesOrCollidesByRule) {
  Scenario pass = corridor("swap: pass");
  auto r = resolve_moves(pass, cells(pass, {"a", "b", "c"}), cells(pass, {"b", "a", "g"}));
  EXPECT_EQ(r.next, cells(pass, {"b", "a", "g"}));
  EXPECT_EQ(r.collided, (std::vector<bool>{false, false, false}));
  Scenario collide = corridor("swap: collide");
  r = resolve_moves(collide, cells(collide, {"a", "b", "c"}), cells(collide, {"b", "a", "g"}));
  EXPECT_EQ(r.next, cells(collide, {"a", "b", "g"}));
  EXPECT_EQ(r.collided, (std::vector<bool>{true, true, false}));
  // A three-cycle is not a swap: a -> b -> f -> ... in a 2x2 loop a, b, f, e.
  Scenario loop = corridor("swap: collide",
                           "  - {start: a, goals: h}\n  - {start: b, goals: d}\n"
                           "  - {start: f, goals: c}\n");
  r = resolve_moves(loop, cells(loop, {"a", "b", "f"}), cells(loop, {"b", "f", "e"}));
  EXPECT_EQ(r.next, cells(loop, {"b", "f", "e"}));
}

TEST(ResolveMoves, GoalCellsHoldSeveralRobotsUnlessRuled) {
  // Robots 1 and 3 both have goal h; g and d are next to it.
  const char* robots = "  - {start: g, goals: h}\n  - {start: a, goals: e}\n  - {start: d, goals: h}\n";
  Scenario shared = corridor("", robots);
  auto r = resolve_moves(shared, cells(shared, {"g", "a", "d"}), cells(shared, {"h", "b", "h"}));
  EXPECT_EQ(r.next, cells(shared, {"h", "b", "h"}));
  Scenario strict = corridor("collide_in_goals: true", robots);
  r = resolve_moves(strict, cells(strict, {"g", "a", "d"}), cells(strict, {"h", "b", "h"}));
  EXPECT_EQ(r.next, cells(strict, {"g", "b", "d"}));
  EXPECT_EQ(r.collided, (std::vector<bool>{true, false, true}));
}

TEST(CompileRules, BlockedMovesStayInPlaceWhenRuled) {
  Scenario s = corridor("blocked_moves: stay");
  auto g = compile(s);
  StateId st = g.start_state();                                    // a, b, c
  for (int p = 0; p < 3; ++p) EXPECT_EQ(g.num_actions(st, p), 4);  // every move is legal
  // Robot 1 moves Left off the map and stays; robot 2 moves Left into a: it is occupied, so
  // robot 2 bounces (-1); robot 3 moves Down to g, its goal (100).
  auto names = g.action_names();
  int left = 2, down = 1;
  ASSERT_EQ(names[left], "Left");
  int local[3] = {left, left, down};
  auto ts = g.transitions(st, g.joint_index(st, local));
  ASSERT_EQ(ts.size(), 1u);
  EXPECT_EQ(g.state_label(ts[0].next), "a,b,g");
  EXPECT_EQ(g.outcome_kind(ts[0].kind).reward_exact, (std::vector<Rational>{0, -1, 100}));
}

TEST(CompileRules, StayActionComesLast) {
  auto g = compile(corridor("stay_action: true"));
  EXPECT_EQ(g.action_names(), (std::vector<std::string>{"Up", "Down", "Left", "Right", "Stay"}));
  auto legal = g.legal_actions(g.start_state(), 0);  // robot 1 in the corner a
  std::vector<std::string> names;
  for (auto a : legal) names.push_back(g.action_names()[a]);
  EXPECT_EQ(names, (std::vector<std::string>{"Down", "Right", "Stay"}));
}

TEST(CompileRules, EveryRobotMustArriveUnderEndAll) {
  // Two robots in a 2x2 square: robot 1 from a to b, robot 2 from e to f.
  std::string y =
      "topology:\n  type: square\n  map: |\n    a b\n    e f\n"
      "robots:\n  - {start: a, goals: b}\n  - {start: e, goals: f}\n"
      "rules: {end: all}\nrewards: {goal: 10, other_goal: 3, step: -1}\n";
  Scenario s = load_scenario_text(y, "all.yaml");
  auto g = compile(s);
  EXPECT_EQ(g.action_names().back(), "Stay");
  auto bf = g.find_state_by_label("b,f");
  ASSERT_TRUE(bf);
  EXPECT_TRUE(g.is_terminal(*bf));
  StateId be = *g.find_state_by_label("b,e");
  EXPECT_FALSE(g.is_terminal(be));
  // Robot 1 is home and may only wait.
  ASSERT_EQ(g.num_actions(be, 0), 1);
  EXPECT_EQ(g.action_names()[g.legal_actions(be, 0)[0]], "Stay");
  // Robot 2 moves Right into f: it gets goal + step = 10 - 1; robot 1 (done) only other_goal.
  auto legal2 = g.legal_actions(be, 1);
  int right = static_cast<int>(std::find(legal2.begin(), legal2.end(), 3) - legal2.begin());
  int local[2] = {0, right};
  auto ts = g.transitions(be, g.joint_index(be, local));
  ASSERT_EQ(ts.size(), 1u);
  EXPECT_EQ(ts[0].next, *bf);
  EXPECT_EQ(g.outcome_kind(ts[0].kind).reward_exact, (std::vector<Rational>{3, 9}));
}

TEST(CompileRules, OverridesWithAWaitingRobotUnderEndAll) {
  std::string y =
      "topology:\n  type: square\n  map: |\n    a b\n    e f\n"
      "robots:\n  - {start: a, goals: b}\n  - {start: e, goals: f}\n"
      "rules: {end: all}\n"
      "overrides:\n  - positions: [b, e]\n    actions: [Stay, Right]\n    outcomes:\n"
      "      - {prob: 1/2, next: [b, f]}\n      - {prob: 1/2, next: [b, e], rewards: [0, -5]}\n";
  auto g = compile(load_scenario_text(y, "wait.yaml"));
  StateId be = *g.find_state_by_label("b,e");
  auto legal2 = g.legal_actions(be, 1);
  int right = static_cast<int>(std::find(legal2.begin(), legal2.end(), 3) - legal2.begin());
  int local[2] = {0, right};
  auto ts = g.transitions(be, g.joint_index(be, local));
  ASSERT_EQ(ts.size(), 2u);
  // Rewards left out follow the rules: robot 2 arrives (100), robot 1 has arrived (other_goal 0).
  EXPECT_EQ(g.state_label(ts[0].next), "b,f");
  EXPECT_EQ(g.outcome_kind(ts[0].kind).reward_exact, (std::vector<Rational>{0, 100}));
  EXPECT_EQ(g.outcome_kind(ts[1].kind).reward_exact, (std::vector<Rational>{0, -5}));
  std::string moving = y;
  moving.replace(moving.find("[Stay, Right]"), 13, "[Left, Right]");
  EXPECT_THROW(load_scenario_text(moving, "wait.yaml"), InputError);
}

TEST(CompileRules, RefusesGamesThatDoNotFit) {
  Scenario s = load_scenario("paper-1");
  // 64 placements pass the quick check (64 x 64 bytes < 10000) but the estimate (~12 KB) does not.
  EXPECT_THROW(compile(s, CompileLimits{10000}), ModelError);
  try {
    compile(s, CompileLimits{10000});
  } catch (const ModelError& e) {
    EXPECT_NE(std::string(e.what()).find("58 states"), std::string::npos) << e.what();
  }
  // 12 robots on a 10x10 grid: 100^12 placements, refused before anything is allocated.
  std::string y = "topology:\n  type: square\n  map: |\n";
  for (int r = 0; r < 10; ++r) {
    y += "   ";
    for (int c = 0; c < 10; ++c) y += " c" + std::to_string(r * 10 + c);
    y += "\n";
  }
  y += "robots:\n";
  for (int i = 0; i < 12; ++i) y += "  - {start: c" + std::to_string(i) + ", goals: c99}\n";
  Scenario big = load_scenario_text(y, "big.yaml");
  EXPECT_THROW(game_size(big), ModelError);
  EXPECT_THROW(compile(big), ModelError);
}

// Every state of the game, and every episode of random play, keeps the invariants: robots on
// free cells of the map, never two in one cell outside a shared goal, terminal exactly when
// the end rule says so, and episodes that end.
void check_invariants(const Scenario& sc, const StochasticGame& g) {
  const int n = sc.num_robots();
  for (StateId s = 0; s < g.num_states(); ++s) {
    auto pos = g.positions(s);
    int on_goal = 0;
    for (int i = 0; i < n; ++i) {
      ASSERT_GE(pos[i], 0);
      ASSERT_LT(pos[i], sc.topology.num_cells());
      EXPECT_FALSE(sc.topology.cell(pos[i]).blocked);
      on_goal += sc.is_goal_of(i, pos[i]) ? 1 : 0;
      for (int j = i + 1; j < n; ++j)
        if (pos[i] == pos[j]) {
          EXPECT_TRUE(sc.shared_cell(pos[i])) << sc.name << " " << g.state_label(s);
        }
    }
    bool should_end = sc.rules.end == EndRule::kFirstGoal ? on_goal > 0 : on_goal == n;
    EXPECT_EQ(g.is_terminal(s), should_end) << sc.name << " " << g.state_label(s);
    for (int j = 0; j < g.num_joint_actions(s); ++j) {
      // A robot moves at most one step: its next cell is its cell or a neighbour.
      for (const auto& t : g.transitions(s, j)) {
        auto next = g.positions(t.next);
        for (int i = 0; i < n; ++i) {
          bool adjacent = next[i] == pos[i];
          for (int m = 0; m < sc.topology.num_moves(); ++m)
            adjacent = adjacent || sc.topology.neighbour(pos[i], m) == next[i];
          EXPECT_TRUE(adjacent) << sc.name << " " << g.state_label(s) << " -> " << g.state_label(t.next);
        }
      }
    }
  }
  Environment env(g, 100000);
  std::int64_t total_steps = 0;
  for (std::uint64_t e = 0; e < 200; ++e) {
    StateId s = env.reset(Rng::derive_seed(42, e));
    for (;;) {
      std::vector<int> local(n);
      for (int p = 0; p < n; ++p) local[p] = static_cast<int>(env.rng().uniform_int(g.num_actions(s, p)));
      StepResult r = env.step(g.joint_index(s, local));
      ASSERT_FALSE(r.truncated) << sc.name << ": an episode of random play did not end";
      s = r.next;
      if (r.terminated) break;
    }
    total_steps += env.steps();
  }
  EXPECT_GT(total_steps, 200);
}

TEST(CompileInvariants, BuiltinsUnderRandomPlay) {
  for (const auto& name : builtin_scenario_names()) {
    Scenario sc = load_scenario(name);
    check_invariants(sc, compile(sc));
  }
}

TEST(CompileInvariants, RicherRulesUnderRandomPlay) {
  // Three robots, an obstacle, a shared goal, Stay, stay-in-place walls, swaps that collide,
  // a one-robot barrier, and the all-arrive end.
  std::string y =
      "parameters: {f: 1/3}\n"
      "topology:\n  type: square\n  diagonals: true\n  map: |\n    a b c\n    d # e\n    g h i\n"
      "robots:\n  - {start: g, goals: c}\n  - {start: i, goals: [a, c]}\n  - {start: b, goals: h}\n"
      "rules: {stay_action: true, blocked_moves: stay, swap: collide, end: all}\n"
      "barriers:\n  - {cell: d, move: Up, fail: f, robot: 1}\n";
  Scenario sc = load_scenario_text(y, "rich.yaml");
  check_invariants(sc, compile(sc));
  y = "topology:\n  type: voxel\n  floors:\n    - |\n      a b\n      c d\n    - |\n      e .\n      f g\n"
      "robots:\n  - {start: e, goals: b}\n  - {start: g, goals: c}\n";
  sc = load_scenario_text(y, "voxel.yaml");
  check_invariants(sc, compile(sc));
  y = "topology:\n  type: graph\n  moves: [Go, Back]\n  cells:\n    x: {Go: y}\n    y: {Go: z, Back: x}\n"
      "    z: {Back: y}\n"
      "robots:\n  - {start: x, goals: z}\n";
  sc = load_scenario_text(y, "graph.yaml");
  check_invariants(sc, compile(sc));
}

// ---- Contests (Scenario::contests): one of k robots entering a cell together gets it ----

// The outcomes of one joint action as "next-state p (r1,r2,...)", in the game's order.
std::vector<std::string> outcomes(const StochasticGame& g, const std::string& state,
                                  const std::vector<std::string>& actions) {
  auto s = g.find_state_by_label(state);
  if (!s) return {"no state " + state};
  std::vector<int> local;
  for (int p = 0; p < g.num_players(); ++p) {
    auto legal = g.legal_actions(*s, p);
    int k = -1;
    for (int a = 0; a < static_cast<int>(legal.size()); ++a)
      if (g.action_names()[legal[a]] == actions[p]) k = a;
    if (k < 0) return {"no action " + actions[p]};
    local.push_back(k);
  }
  std::vector<std::string> out;
  for (const auto& t : g.transitions(*s, g.joint_index(*s, local))) {
    const auto& k = g.outcome_kind(t.kind);
    std::string r;
    for (const auto& x : k.reward_exact) r += (r.empty() ? "" : ",") + to_string(x);
    out.push_back(g.state_label(t.next) + " " + to_string(k.prob_exact) + " (" + r + ")");
  }
  return out;
}

// Paper-2's overrides and the same contests written as `contests:` compile to the same game,
// transition for transition (next state, exact probability, exact rewards, in order).
TEST(Contests, PaperTwoAsContestsIsThePaperTwoGame) {
  std::string y(builtin_scenario_yaml("paper-2"));
  y = y.substr(0, y.find("overrides:"));
  y += "contests:\n"
       "  - {cell: 7, from: [5, 6], win: [p, p], none: 1 - 2*p}\n"
       "  - {cell: 7, from: [4, 5], win: [q, 0], none: 1 - q}\n"
       "  - {cell: 7, from: [6, 4], win: [0, q], none: 1 - q}\n";
  for (const char* p : {"1/3", "1/5"}) {
    ParamOverrides set{{"p", Rational(p)}};
    auto a = compile(load_scenario("paper-2", set));
    auto b = compile(load_scenario_text(y, "paper-2-contests.yaml", set));
    ASSERT_EQ(a.num_states(), b.num_states());
    for (StateId s = 0; s < a.num_states(); ++s) {
      ASSERT_EQ(a.state_label(s), b.state_label(s));
      ASSERT_EQ(a.num_joint_actions(s), b.num_joint_actions(s));
      for (int j = 0; j < a.num_joint_actions(s); ++j) {
        auto ta = a.transitions(s, j), tb = b.transitions(s, j);
        ASSERT_EQ(ta.size(), tb.size()) << a.state_label(s) << " joint " << j;
        for (std::size_t k = 0; k < ta.size(); ++k) {
          EXPECT_EQ(ta[k].next, tb[k].next);
          EXPECT_EQ(a.outcome_kind(ta[k].kind).prob_exact, b.outcome_kind(tb[k].kind).prob_exact);
          EXPECT_EQ(a.outcome_kind(ta[k].kind).reward_exact, b.outcome_kind(tb[k].kind).reward_exact);
        }
      }
    }
  }
}

// passage-3 with its parameters set to values of our own: centre robot 1/2, each lateral
// 1/5, nobody 1 - 1/2 - 2/5 = 1/10; two lateral robots 1/4 each; centre against lateral 1/3.
ParamOverrides passage_params() {
  return {{"p", Rational(1, 4)},
          {"q", Rational(1, 3)},
          {"centre3", Rational(1, 2)},
          {"lateral3", Rational(1, 5)}};
}

TEST(Contests, ThreeWayContestForTheGoal) {
  auto g = compile(load_scenario("passage-3", passage_params()));
  // Robots 1, 2, 3 in 5, 6, 4, all go for 7: the winner is paid 100, the others 50 (another
  // robot's goal); the losers stay and nobody collides.
  EXPECT_EQ(outcomes(g, "5,6,4", {"NE", "NW", "N"}),
            (std::vector<std::string>{"7,6,4 1/5 (100,50,50)", "5,7,4 1/5 (50,100,50)",
                                      "5,6,7 1/2 (50,50,100)", "5,6,4 1/10 (0,0,0)"}));
  // The same robots in other cells: the contest is by cells, whoever stands there.
  EXPECT_EQ(outcomes(g, "4,5,6", {"N", "NE", "NW"}),
            (std::vector<std::string>{"7,5,6 1/2 (100,50,50)", "4,7,6 1/5 (50,100,50)",
                                      "4,5,7 1/5 (50,50,100)", "4,5,6 1/10 (0,0,0)"}));
}

TEST(Contests, TwoWayContestWhileTheThirdRobotMovesOn) {
  auto g = compile(load_scenario("passage-3", passage_params()));
  // Robot 3 climbs from 1 to 4 while the lateral robots contest the goal (1/4 each).
  EXPECT_EQ(
      outcomes(g, "5,6,1", {"NE", "NW", "N"}),
      (std::vector<std::string>{"7,6,4 1/4 (100,50,50)", "5,7,4 1/4 (50,100,50)", "5,6,4 1/2 (0,0,0)"}));
  // Centre against lateral (robot 3 from 4 against robot 2 from 6): the centre gets it w.p. 1/3.
  EXPECT_EQ(outcomes(g, "2,6,4", {"N", "NW", "N"}),
            (std::vector<std::string>{"5,6,7 1/3 (50,50,100)", "5,6,4 2/3 (0,0,0)"}));
  // A robot following a contestant into its cell bounces when that contestant loses and stays:
  // robot 3 goes 2 -> 5 behind robot 1. Robot 1 wins (1/4): robot 3 follows into 5.
  // Robot 2 wins or nobody does: robot 1 stays in 5, robot 3 bounces back (collision -1).
  EXPECT_EQ(
      outcomes(g, "5,6,2", {"NE", "NW", "N"}),
      (std::vector<std::string>{"7,6,5 1/4 (100,50,50)", "5,7,2 1/4 (50,100,49)", "5,6,2 1/2 (0,0,-1)"}));
}

TEST(Contests, ARobotStayingInTheCellLeavesItToTheRules) {
  // Contest for b from a and c; robot 3 sits in b. When it stays, the rules decide (both
  // bounce); when it leaves, the contest does.
  std::string y =
      "topology:\n  type: square\n  map: |\n    a b c\n    d e f\n    g h i\n"
      "robots:\n  - {start: a, goals: i}\n  - {start: c, goals: g}\n  - {start: b, goals: h}\n"
      "rules: {stay_action: true}\n"
      "contests:\n  - {cell: b, from: [a, c], win: [1/3, 1/2], none: 1/6}\n";
  auto g = compile(load_scenario_text(y, "contest.yaml"));
  EXPECT_EQ(outcomes(g, "a,c,b", {"Right", "Left", "Stay"}), (std::vector<std::string>{"a,c,b 1 (-1,-1,0)"}));
  EXPECT_EQ(outcomes(g, "a,c,b", {"Right", "Left", "Down"}),
            (std::vector<std::string>{"b,c,e 1/3 (0,0,0)", "a,b,e 1/2 (0,0,0)", "a,c,e 1/6 (0,0,0)"}));
  // A third robot entering too, from a cell the contest does not list: the rules again.
  EXPECT_EQ(outcomes(g, "a,c,e", {"Right", "Left", "Up"}), (std::vector<std::string>{"a,c,e 1 (-1,-1,-1)"}));
  // Only the two contestants enter b; the third robot elsewhere stays.
  EXPECT_EQ(outcomes(g, "a,c,d", {"Right", "Left", "Stay"}),
            (std::vector<std::string>{"b,c,d 1/3 (0,0,0)", "a,b,d 1/2 (0,0,0)", "a,c,d 1/6 (0,0,0)"}));
}

// Bad input: one line with file:line:column and the field.
std::string load_error(const std::string& y) {
  try {
    load_scenario_text(y, "bad.yaml");
  } catch (const InputError& e) {
    return e.what();
  }
  return "no error";
}

TEST(Contests, BadInputNamesTheFileLineColumnAndField) {
  std::string base(builtin_scenario_yaml("passage-3"));
  base = base.substr(0, base.find("contests:"));
  auto with = [&](const std::string& tail) { return base + tail; };
  const int line = static_cast<int>(std::count(base.begin(), base.end(), '\n')) + 2;
  const std::string at = "bad.yaml:" + std::to_string(line) + ":";
  std::string e = load_error(with("contests:\n  - {cell: 7, from: [5, 6], win: [p, p], none: 1/2}\n"));
  EXPECT_NE(e.find(at + "48: field 'contests[0].none'"), std::string::npos) << e;
  EXPECT_NE(e.find("sum to 7/6, not 1"), std::string::npos) << e;
  e = load_error(with("contests:\n  - {cell: 7, from: [5, 6], win: [p, p]}\n"));
  EXPECT_NE(e.find(at + "34: field 'contests[0].win'"), std::string::npos) << e;
  e = load_error(with("contests:\n  - {cell: 7, from: [5, 1], win: [p, p], none: 1 - 2*p}\n"));
  EXPECT_NE(e.find(at + "25: field 'contests[0].from'"), std::string::npos) << e;
  EXPECT_NE(e.find("no move leads from 1 into 7"), std::string::npos) << e;
  e = load_error(with("contests:\n  - {cell: 7, from: [5, 6], win: [p]}\n"));
  EXPECT_NE(e.find("field 'contests[0].win'"), std::string::npos) << e;
  e = load_error(with("contests:\n  - {cell: 7, from: [5, 6], win: [p, 3/2], none: 0}\n"));
  EXPECT_NE(e.find("outside [0, 1]"), std::string::npos) << e;
  // An override must name a cell and an action for each of the three robots.
  e =
      load_error(with("overrides:\n  - positions: [5, 6]\n    actions: [NE, NW]\n"
                      "    outcomes: [{prob: 1, next: [7, 6]}]\n"));
  EXPECT_NE(e.find("bad.yaml:" + std::to_string(line) + ":16: field 'overrides[0].positions'"),
            std::string::npos)
      << e;
  EXPECT_NE(e.find("expected a list of 3 cells"), std::string::npos) << e;
  // Outcome probabilities that do not sum to 1.
  e =
      load_error(with("overrides:\n  - positions: [5, 6, 4]\n    actions: [NE, NW, N]\n"
                      "    outcomes: [{prob: p, next: [7, 6, 4]}, {prob: p, next: [5, 7, 4]}]\n"));
  EXPECT_NE(e.find("bad.yaml:" + std::to_string(line + 2) + ":15: field 'overrides[0].outcomes'"),
            std::string::npos)
      << e;
  EXPECT_NE(e.find("sum to 2/3, not 1"), std::string::npos) << e;
}

}  // namespace
}  // namespace nashgrid
