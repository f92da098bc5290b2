#include "nashgrid/scenario/scenario.h"

#include <algorithm>

namespace nashgrid {

std::vector<std::string> Scenario::action_names() const {
  std::vector<std::string> names = topology.move_names();
  if (has_stay()) names.push_back("Stay");
  return names;
}

bool Scenario::shared_cell(int c) const {
  if (rules.collide_in_goals) return false;
  for (const auto& r : robots)
    if (std::find(r.goals.begin(), r.goals.end(), c) != r.goals.end()) return true;
  return false;
}

bool Scenario::is_goal_of(int robot, int c) const {
  const auto& g = robots[robot].goals;
  return std::find(g.begin(), g.end(), c) != g.end();
}

std::vector<int> Scenario::legal_actions(int c) const {
  std::vector<int> out;
  int n = topology.num_moves() + (has_stay() ? 1 : 0);
  for (int a = 0; a < n; ++a)
    if (action_target(c, a) != Topology::kNone) out.push_back(a);
  return out;
}

int Scenario::action_target(int c, int a) const {
  if (a == stay_action_index()) return rules.stay_action ? c : Topology::kNone;
  int t = topology.neighbour(c, a);
  if (t == Topology::kNone && rules.blocked_moves == BlockedMoveRule::kStay) return c;
  return t;
}

std::string to_string(BlockedMoveRule r) { return r == BlockedMoveRule::kStay ? "stay" : "unavailable"; }
std::string to_string(SwapRule r) { return r == SwapRule::kCollide ? "collide" : "pass"; }
std::string to_string(EndRule r) { return r == EndRule::kAllGoals ? "all" : "first"; }

}  // namespace nashgrid
