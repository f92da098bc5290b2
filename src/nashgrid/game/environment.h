// Simulation over a compiled game, in the manner of PettingZoo's ParallelEnv: reset with a
// seed, step with one joint action, read rewards and termination. Outcomes are drawn with
// nashgrid::Rng only, so the same seed gives the same episode on every machine.
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include "nashgrid/core/random.h"
#include "nashgrid/game/stochastic_game.h"

namespace nashgrid {

struct StepResult {
  StateId next;
  std::span<const double> rewards;  // valid until the next step()
  bool terminated;                  // entered a terminal state
  bool truncated;                   // hit the step limit
  int outcome = 0;                  // which of transitions(state, joint) happened
};

class Environment {
 public:
  // max_steps = 0: no limit.
  explicit Environment(const StochasticGame& game, std::int64_t max_steps = 0);

  StateId reset(std::uint64_t seed);
  // Starts a new episode without reseeding (continues the random stream).
  StateId restart();
  StepResult step(int joint_action);

  StateId state() const { return state_; }
  std::int64_t steps() const { return steps_; }
  const StochasticGame& game() const { return *game_; }
  Rng& rng() { return rng_; }

 private:
  const StochasticGame* game_;
  std::int64_t max_steps_;
  Rng rng_;
  StateId state_;
  std::int64_t steps_ = 0;
  std::vector<double> rewards_;
};

// Draws one transition of (s, joint) with rng; used by the environment and by learners
// that sample models.
const Transition& sample_transition(const StochasticGame& game, StateId s, int joint, Rng& rng);

}  // namespace nashgrid
