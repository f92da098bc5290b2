// Friend-Q (Littman 2001, "Friend-or-Foe Q-learning in General-Sum Games", ICML): every
// player treats the others as friends who help it to its best joint action, so
// V^i(s) = max_a Q^i(s, a), and player i plays its own part of its first best joint action
// (joint actions in row-major order; the first maximum is the deterministic tie rule).
#pragma once

#include "nashgrid/learning/joint_action_learner.h"

namespace nashgrid {

class FriendQLearner : public JointActionLearner {
 public:
  FriendQLearner(const StochasticGame& game, const LearnerOptions& options);

 protected:
  void solve_stage(StateId s, std::span<const double> q_s, std::span<double> policy,
                   std::span<double> values) override;
};

}  // namespace nashgrid
