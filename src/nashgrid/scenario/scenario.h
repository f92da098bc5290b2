// The typed, validated description of a multi-robot grid scenario: a topology, n robots with
// starts and goals, the movement and collision rules, rewards, transition noise and the
// discount. The loader (scenario/loader.h) builds it from YAML; game/compile.h turns it into a
// StochasticGame. Rules and defaults are documented in docs/scenarios.md.
#pragma once

#include <string>
#include <vector>

#include "nashgrid/core/error.h"
#include "nashgrid/core/rational.h"
#include "nashgrid/topology/topology.h"

namespace nashgrid {

// What a move that would leave the map or enter an obstacle does.
enum class BlockedMoveRule {
  kUnavailable,  // the action is not legal there (default; the paper's tables)
  kStay,         // the action is legal and the robot stays where it is
};

// What two robots exchanging cells in one step do.
enum class SwapRule {
  kPass,     // they pass through each other (default; only entering one cell collides)
  kCollide,  // both bounce back and get the collision reward
};

// When the game is over.
enum class EndRule {
  kFirstGoal,  // as soon as some robot is on one of its goals (default)
  kAllGoals,   // when every robot is on one of its goals; finished robots wait (action Stay)
};

struct Rules {
  BlockedMoveRule blocked_moves = BlockedMoveRule::kUnavailable;
  bool stay_action = false;       // every robot may also choose "Stay"
  bool collide_in_goals = false;  // false: goal cells hold any number of robots
  SwapRule swap = SwapRule::kPass;
  EndRule end = EndRule::kFirstGoal;
};

struct Rewards {
  Rational goal = 100;      // this robot reaches one of its goals
  Rational other_goal = 0;  // per other robot that reaches one of its goals in the step
  Rational collision = -1;  // this robot bounces back or is bumped into
  Rational step = 0;        // every step this robot is still playing
};

struct Robot {
  std::string name;
  int start = 0;           // cell index
  std::vector<int> goals;  // cell indices, at least one
  Rewards rewards;
  SourceLocation where;  // of the robot's entry, for later errors
};

// A move from `cell` that fails with probability `fail` (the robot stays in place): Hu and
// Wellman's barrier. It applies to every robot unless `robot` >= 0.
struct Barrier {
  int cell = 0;
  int move = 0;
  int robot = -1;
  Rational fail;
  SourceLocation where;
};

// The full outcome distribution of one joint action in one joint position, replacing the
// rules there (the paper's Scenario II contests at the goal).
struct OutcomeOverride {
  struct Outcome {
    Rational prob;
    std::vector<int> next;          // cell per robot
    std::vector<Rational> rewards;  // per robot
  };
  std::vector<int> positions;  // cell per robot
  std::vector<int> actions;    // action index (into action_names()) per robot
  std::vector<Outcome> outcomes;
  SourceLocation where;
};

struct Parameter {
  std::string name;
  Rational value;
  std::string expression;  // as written (before any --set)
  bool overridden = false;
};

struct Scenario {
  std::string name;
  std::string description;
  std::string source;  // file path or "<builtin:NAME>"
  Topology topology;
  Rules rules;
  std::vector<Robot> robots;
  Rational discount = Rational(99, 100);
  bool discount_is_default = false;  // no `discount:` in the file and none set: 99/100 applies
  std::vector<Parameter> parameters;
  std::vector<Barrier> barriers;
  std::vector<OutcomeOverride> overrides;

  int num_robots() const { return static_cast<int>(robots.size()); }
  // The topology's moves, then "Stay" when some robot can stay (stay_action, or waiting
  // after its goal under EndRule::kAllGoals).
  std::vector<std::string> action_names() const;
  int stay_action_index() const { return topology.num_moves(); }
  bool has_stay() const { return rules.stay_action || rules.end == EndRule::kAllGoals; }
  // Whether two or more robots may share cell c (a goal cell when collide_in_goals is false).
  bool shared_cell(int c) const;
  bool is_goal_of(int robot, int c) const;
  // Actions (indices into action_names()) a robot at cell c may choose while still playing,
  // in the fixed order of action_names().
  std::vector<int> legal_actions(int c) const;
  // Where action a from cell c leads if nothing interferes (c itself for Stay and, under
  // BlockedMoveRule::kStay, for a move off the map); kNone when a is not legal at c.
  int action_target(int c, int a) const;
};

std::string to_string(BlockedMoveRule r);
std::string to_string(SwapRule r);
std::string to_string(EndRule r);

}  // namespace nashgrid
