// The one interface of every multi-agent learner in self-play: the population of agents that
// play a stochastic game, each keeping its own tables, is one Learner. The experiment loop
// asks it for the joint action its current stage policy draws ("exploit"), feeds back the
// observed transition, and reads Q-values and stage policies for the metrics.
// Algorithms: Nash-Q (Hu & Wellman 2003), Friend-Q and Foe-Q (Littman 2001), CE-Q (Greenwald
// & Hall 2003), independent Q-learning, WoLF-PHC (Bowling & Veloso 2002).
#pragma once

#include <cstdint>
#include <memory>
#include <span>
#include <string>

#include "nashgrid/core/random.h"
#include "nashgrid/equilibrium/stage_solver.h"
#include "nashgrid/game/stochastic_game.h"
#include "nashgrid/learning/learning_rate.h"
#include "nashgrid/learning/state_io.h"

namespace nashgrid {

enum class Algorithm {
  kNashQ,
  kIndependentQ,
  kFriendQ,
  kFoeQ,
  kCeqUtilitarian,
  kCeqEgalitarian,
  kCeqRepublican,
  kCeqLibertarian,
  kWolfPhc
};

// Command-line names: nashq iql friend foe ceq-u ceq-e ceq-r ceq-l wolf.
Algorithm parse_algorithm(const std::string& name);  // throws InputError (field "--algo")
std::string algorithm_name(Algorithm a);

struct LearnerOptions {
  Algorithm algorithm = Algorithm::kNashQ;
  LearningRate alpha;             // default 1 / n(s, a)
  double q_init = 0.0;            // every Q entry starts here (terminal states stay 0)
  SelectionRule selection;        // Nash-Q's stage equilibrium; default first from label 0
  double wolf_delta_win = 0.01;   // WoLF-PHC policy step when winning
  double wolf_delta_lose = 0.04;  // ... and when losing (Bowling & Veloso: delta_l > delta_w)
};

class Learner {
 public:
  virtual ~Learner() = default;

  const StochasticGame& game() const { return *game_; }
  int num_players() const { return game_->num_players(); }

  // Draws the joint action (index among s's joint actions) from the agents' current stage
  // policy in non-terminal s. May solve the stage game of s (cached until Q(s) changes).
  virtual int exploit(StateId s, Rng& rng) = 0;

  // One learning step after the agents played `joint` in s, received `rewards` (one per
  // player) and moved to `next`; a terminal `next` is worth 0 to everyone.
  virtual void update(StateId s, int joint, std::span<const double> rewards, StateId next) = 0;

  // Player `player`'s value estimate for joint action `joint` in s: Q^player(s, joint) for
  // the joint-action learners; Q^player(s, a_player) for the learners that keep Q over their
  // own actions only (independent Q, WoLF-PHC).
  virtual double q(StateId s, int joint, int player) const = 0;
  // Whether the agents keep Q over joint actions (q() is then the table itself).
  virtual bool joint_action_values() const = 0;
  // How many times the entry (s, joint) was updated. For own-action learners: the entry is
  // visited when every player's own entry was (the minimum of their counts).
  virtual std::uint64_t visits(StateId s, int joint) const = 0;

  // The agents' current stage policy in s, as each player's marginal mixed strategy,
  // concatenated player after player (size: sum of the players' action counts).
  virtual void stage_strategies(StateId s, std::span<double> out) = 0;
  // The current stage policy as a distribution over s's joint actions (the product of the
  // marginals, except for CE-Q's correlated u/e/r policies).
  virtual void stage_joint_policy(StateId s, std::span<double> out) = 0;

  // Full state for checkpoints; load() expects a learner made with the same game and options.
  virtual void save(StateWriter& w) const = 0;
  virtual void load(StateReader& r) = 0;

 protected:
  explicit Learner(const StochasticGame& game) : game_(&game) {}
  const StochasticGame* game_;
};

std::unique_ptr<Learner> make_learner(const StochasticGame& game, const LearnerOptions& options);

}  // namespace nashgrid
