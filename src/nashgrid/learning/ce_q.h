// Correlated-Q (Greenwald & Hall 2003, "Correlated-Q Learning", ICML): V^i(s') is player i's
// expected Q under a correlated equilibrium of the stage game (Q^1(s'), ..., Q^n(s')),
// chosen by an objective: utilitarian (max sum), egalitarian (max min), republican (max max)
// or libertarian (each agent maximises its own payoff, so agent i uses its own CE sigma^i).
// The agents act on the joint distribution: u/e/r draw one joint action from the shared CE
// (a common correlation device, the run's Rng); under l each agent draws from its own CE
// and plays its own part.
#pragma once

#include "nashgrid/equilibrium/linear_programs.h"
#include "nashgrid/learning/joint_action_learner.h"

namespace nashgrid {

class CeQLearner : public JointActionLearner {
 public:
  CeQLearner(const StochasticGame& game, const LearnerOptions& options, CeObjective objective);

 protected:
  void solve_stage(StateId s, std::span<const double> q_s, std::span<double> policy,
                   std::span<double> values) override;

 private:
  CeObjective objective_;
  NormalFormGame<double> stage_;  // reused while the shape stays the same
};

}  // namespace nashgrid
