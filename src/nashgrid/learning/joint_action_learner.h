// The common part of the learners that keep, for every player j, Q^j(s, a) over joint
// actions a and back up a stage-game value of the next state (Nash-Q, Friend-Q, Foe-Q,
// CE-Q; Hu & Wellman 2003, Littman 2001, Greenwald & Hall 2003):
//   Q^j(s,a) <- (1 - alpha) Q^j(s,a) + alpha (r^j + beta V^j(s')),  V^j(terminal) = 0,
// where V^j(s') and the stage policy of s' come from solving the stage game (Q^1(s'), ...,
// Q^n(s')). The table is laid out q[(joint_offset(s) + a) * n + j], so Q(s) is a
// NormalFormGame payoff block solved in place; the solution is cached per state and
// recomputed only after Q(s) changed.
#pragma once

#include <vector>

#include "nashgrid/learning/learner.h"

namespace nashgrid {

class JointActionLearner : public Learner {
 public:
  // How a subclass's stage policy is stored in its per-state slot.
  enum class PolicyLayout {
    kMarginals,       // each player's mixed strategy, concatenated (sum of action counts)
    kJoint,           // one distribution over joint actions
    kJointPerPlayer,  // one distribution over joint actions per player (libertarian CE-Q)
  };

  int exploit(StateId s, Rng& rng) override;
  void update(StateId s, int joint, std::span<const double> rewards, StateId next) override;
  double q(StateId s, int joint, int player) const override {
    return q_[(game_->joint_offset(s) + static_cast<std::size_t>(joint)) * n_ + player];
  }
  bool joint_action_values() const override { return true; }
  std::uint64_t visits(StateId s, int joint) const override {
    return visits_[game_->joint_offset(s) + static_cast<std::size_t>(joint)];
  }
  void stage_strategies(StateId s, std::span<double> out) override;
  void stage_joint_policy(StateId s, std::span<double> out) override;
  void save(StateWriter& w) const override;
  void load(StateReader& r) override;

  // Q(s) as a payoff block [joint * n + player].
  std::span<const double> stage_q(StateId s) const {
    return {q_.data() + game_->joint_offset(s) * n_,
            static_cast<std::size_t>(game_->num_joint_actions(s)) * n_};
  }
  // V(s) per player under the current stage solution (solving it if stale); 0 if terminal.
  std::span<const double> stage_values(StateId s);

 protected:
  JointActionLearner(const StochasticGame& game, const LearnerOptions& options, PolicyLayout layout);
  // Fills the stage policy slot of s (layout as declared) and each player's value from
  // payoffs q_s ([joint * n + player]).
  virtual void solve_stage(StateId s, std::span<const double> q_s, std::span<double> policy,
                           std::span<double> values) = 0;
  // Action counts of the players in s.
  std::span<const int> num_actions(StateId s) const {
    return {num_actions_.data() + static_cast<std::size_t>(s) * n_, n_};
  }
  std::size_t n_;

 private:
  void ensure_solved(StateId s);
  LearnerOptions options_;
  PolicyLayout layout_;
  double discount_;
  std::vector<double> q_;
  std::vector<std::uint64_t> visits_;
  std::vector<int> num_actions_;           // [s * n + p]
  std::vector<double> values_;             // [s * n + p]
  std::vector<std::uint8_t> stale_;        // [s]
  std::vector<std::size_t> policy_first_;  // [s] -> into policy_, size S + 1
  std::vector<double> policy_;
  std::vector<double> zeros_;
};

// Decoding joint actions: player p's local action index in joint `joint` of s.
int local_action(const StochasticGame& game, StateId s, int joint, int player);

}  // namespace nashgrid
