// Compiles a Scenario into the tabular stochastic game: one state per placement of the robots
// on free cells (no two in a cell outside shared goal cells), each robot's legal moves in the
// topology's order, and the transition law from the rules (barriers, simultaneous moves,
// bounce-back collisions, outcome overrides). The rules are documented in docs/scenarios.md.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include "nashgrid/game/stochastic_game.h"
#include "nashgrid/scenario/scenario.h"

namespace nashgrid {

struct CompileLimits {
  // Refuse games whose tables would take more than this many bytes (estimated beforehand).
  std::size_t max_bytes = std::size_t{2} << 30;
};

// Sizes of the game a scenario compiles to, computed without building it.
struct GameSize {
  std::int64_t states = 0;
  std::int64_t terminal_states = 0;
  std::int64_t joint_actions = 0;  // summed over non-terminal states
  std::size_t estimated_bytes = 0;
};
GameSize game_size(const Scenario& scenario);

// Throws ModelError when the game would not fit within `limits`.
StochasticGame compile(const Scenario& scenario);
StochasticGame compile(const Scenario& scenario, const CompileLimits& limits);

// One robot's joint step under the rules, exposed for tests and for drawing: where each robot
// ends up, and who collided, given the cells each one tries to reach (a robot that stays
// "tries" its own cell).
struct MoveResolution {
  std::vector<int> next;
  std::vector<bool> collided;
};
MoveResolution resolve_moves(const Scenario& scenario, const std::vector<int>& from,
                             const std::vector<int>& target);
// The same into `res`, reusing its storage (compile calls it once per outcome).
void resolve_moves(const Scenario& scenario, const std::vector<int>& from, const std::vector<int>& target,
                   MoveResolution& res);

}  // namespace nashgrid
