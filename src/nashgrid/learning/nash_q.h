// Nash-Q learning (Hu & Wellman 2003, "Nash Q-Learning for General-Sum Stochastic Games",
// JMLR 4): V^j(s') is player j's *expected* payoff under a stage Nash equilibrium of
// (Q^1(s'), ..., Q^n(s')), the equilibrium chosen by a named selection rule through the
// StageSolver seam (default: Lemke-Howson's first equilibrium from label 0, as the paper).
#pragma once

#include "nashgrid/learning/joint_action_learner.h"

namespace nashgrid {

class NashQLearner : public JointActionLearner {
 public:
  NashQLearner(const StochasticGame& game, const LearnerOptions& options);

 protected:
  void solve_stage(StateId s, std::span<const double> q_s, std::span<double> policy,
                   std::span<double> values) override;

 private:
  StageSolver solver_;
};

}  // namespace nashgrid
