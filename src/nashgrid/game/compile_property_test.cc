// Randomized cross-checks of compile(): collision resolution against an independent
// synchronous formulation, and whole random scenarios against the game's invariants.
#include <gtest/gtest.h>
#include <rapidcheck/gtest.h>

#include "nashgrid/game/compile.h"
#include "nashgrid/scenario/loader.h"

namespace nashgrid {
namespace {

// The rule as a least fixed point, computed in synchronous rounds (every robot's fate in a
// round is decided from the previous round's positions), where resolve_moves() bounces robots
// one at a time in place. The bounce set B is the least set with: a moving robot i is in B
// when (swap: collide) it exchanges cells with another moving robot, or when its target is
// not a shared cell and some other robot's position under B is that target. The map from B
// to its consequences is monotone, so both computations must end at the same set.
MoveResolution reference_resolution(const Scenario& s, const std::vector<int>& from,
                                    const std::vector<int>& target) {
  const int n = s.num_robots();
  std::vector<bool> bounced(n, false);
  auto moving = [&](int i) { return target[i] != from[i]; };
  for (;;) {
    std::vector<int> pos(n);
    for (int i = 0; i < n; ++i) pos[i] = bounced[i] ? from[i] : target[i];
    std::vector<bool> next = bounced;
    for (int i = 0; i < n; ++i) {
      if (!moving(i)) continue;
      for (int j = 0; j < n; ++j) {
        if (j == i) continue;
        if (s.rules.swap == SwapRule::kCollide && moving(j) && target[i] == from[j] && target[j] == from[i])
          next[i] = true;
        if (!bounced[i] && !s.shared_cell(target[i]) && pos[j] == target[i]) next[i] = true;
      }
    }
    if (next == bounced) break;
    bounced = next;
  }
  MoveResolution r{std::vector<int>(n), bounced};
  for (int i = 0; i < n; ++i) r.next[i] = bounced[i] ? from[i] : target[i];
  return r;
}

// A random w x h square map with obstacles, 1 to max_robots robots and random rules, as YAML.
std::string random_scenario_yaml(int max_robots) {
  const int w = *rc::gen::inRange(2, 5), h = *rc::gen::inRange(1, 4);
  std::vector<bool> blocked(w * h);
  for (int c = 0; c < w * h; ++c) blocked[c] = *rc::gen::inRange(0, 6) == 0;
  std::vector<int> free;
  for (int c = 0; c < w * h; ++c)
    if (!blocked[c]) free.push_back(c);
  RC_PRE(free.size() >= 2u);
  const int robots = *rc::gen::inRange(1, std::min<int>(max_robots, static_cast<int>(free.size())) + 1);
  auto starts = *rc::gen::unique<std::vector<int>>(robots, rc::gen::elementOf(free));
  std::string y = "topology:\n  type: square\n  diagonals: " +
                  std::string(*rc::gen::arbitrary<bool>() ? "true" : "false") + "\n  map: |\n";
  for (int r = 0; r < h; ++r) {
    y += "   ";
    for (int c = 0; c < w; ++c) y += blocked[r * w + c] ? " #" : " c" + std::to_string(r * w + c);
    y += "\n";
  }
  y += "robots:\n";
  for (int i = 0; i < robots; ++i) {
    int goal = *rc::gen::elementOf(free);
    RC_PRE(goal != starts[i]);
    y += "  - {start: c" + std::to_string(starts[i]) + ", goals: c" + std::to_string(goal) + "}\n";
  }
  y += "rules: {stay_action: " + std::string(*rc::gen::arbitrary<bool>() ? "true" : "false") +
       ", blocked_moves: " + (*rc::gen::arbitrary<bool>() ? "stay" : "unavailable") +
       ", collide_in_goals: " + (*rc::gen::arbitrary<bool>() ? "true" : "false") +
       ", swap: " + (*rc::gen::arbitrary<bool>() ? "pass" : "collide") +
       ", end: " + (*rc::gen::arbitrary<bool>() ? "first" : "all") + "}\n";
  // A barrier with a random failure probability on the first robot's first available move.
  int k = *rc::gen::inRange(0, 9);
  y += "parameters: {f: " + std::to_string(k) + "/8}\n";
  const int s0 = starts[0], x = s0 % w, row = s0 / w;
  std::string move = row > 0 && !blocked[s0 - w]       ? "Up"
                     : row + 1 < h && !blocked[s0 + w] ? "Down"
                     : x > 0 && !blocked[s0 - 1]       ? "Left"
                     : x + 1 < w && !blocked[s0 + 1]   ? "Right"
                                                       : "";
  if (!move.empty()) y += "barriers:\n  - {cell: c" + std::to_string(s0) + ", move: " + move + ", fail: f}\n";
  return y;
}

RC_GTEST_PROP(CompileProperty, ResolutionMatchesTheSynchronousFixedPoint, ()) {
  std::string yaml = random_scenario_yaml(5);
  Scenario s;
  try {
    s = load_scenario_text(yaml, "random.yaml");
  } catch (const InputError&) {
    RC_DISCARD("unreachable goal or start on a goal");
  }
  const int n = s.num_robots();
  // Random legal placement and random legal actions from it.
  std::vector<int> from;
  for (const auto& r : s.robots) from.push_back(r.start);
  std::vector<int> target(n);
  for (int i = 0; i < n; ++i) {
    auto legal = s.legal_actions(from[i]);
    RC_PRE(!legal.empty());
    target[i] = s.action_target(from[i], *rc::gen::elementOf(legal));
    if (*rc::gen::inRange(0, 5) == 0) target[i] = from[i];  // a failed move or a waiting robot
  }
  MoveResolution got = resolve_moves(s, from, target), want = reference_resolution(s, from, target);
  RC_ASSERT(got.next == want.next);
  RC_ASSERT(got.collided == want.collided);
  // Never two robots in a cell that is not shared.
  for (int i = 0; i < n; ++i)
    for (int j = i + 1; j < n; ++j) RC_ASSERT(got.next[i] != got.next[j] || s.shared_cell(got.next[i]));
}

RC_GTEST_PROP(CompileProperty, RandomScenariosCompileToConsistentGames, ()) {
  // Two robots keep each game small (at most 12 cells, 9 actions: ~12k joint actions).
  std::string yaml = random_scenario_yaml(2);
  Scenario s;
  try {
    s = load_scenario_text(yaml, "random.yaml");
  } catch (const InputError&) {
    RC_DISCARD("unreachable goal or start on a goal");
  }
  StochasticGame g = compile(s);
  RC_ASSERT(g.positions(g.start_state())[0] == s.robots[0].start);
  for (StateId st = 0; st < g.num_states(); ++st) {
    auto pos = g.positions(st);
    for (int i = 0; i < s.num_robots(); ++i)
      for (int j = i + 1; j < s.num_robots(); ++j) RC_ASSERT(pos[i] != pos[j] || s.shared_cell(pos[i]));
    for (int j = 0; j < g.num_joint_actions(st); ++j) {
      Rational total = 0;
      for (const auto& t : g.transitions(st, j)) total += g.outcome_kind(t.kind).prob_exact;
      RC_ASSERT(total == 1);
    }
  }
}

}  // namespace
}  // namespace nashgrid
