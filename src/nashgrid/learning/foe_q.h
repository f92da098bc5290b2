// Foe-Q (Littman 2001, "Friend-or-Foe Q-learning in General-Sum Games"; for two players it
// is Littman's 1994 Minimax-Q): each player treats the others as one adversary, the coalition
// of the others choosing a joint action, so
//   V^i(s) = max_{pi_i} min_{a_-i} sum_{a_i} pi_i(a_i) Q^i(s, a_i, a_-i),
// and plays a maximin strategy. Any number of players: player i's table is the zero-sum
// two-player game between i (rows: its actions) and the coalition (columns: the others' joint
// actions, row-major in player order). Its maximin pair is computed as a Nash equilibrium of
// the zero-sum bimatrix game (Q^i, -Q^i) by Lemke-Howson (first from label 0): in a zero-sum
// game every equilibrium is a pair of maximin strategies with the game's value (von Neumann),
// and pivoting is two orders of magnitude faster than the linear program; the tests
// cross-check the values against equilibrium/linear_programs.h's solve_zero_sum and
// coalition_maximin.
#pragma once

#include <vector>

#include "nashgrid/learning/joint_action_learner.h"

namespace nashgrid {

class FoeQLearner : public JointActionLearner {
 public:
  FoeQLearner(const StochasticGame& game, const LearnerOptions& options);

 protected:
  void solve_stage(StateId s, std::span<const double> q_s, std::span<double> policy,
                   std::span<double> values) override;

 private:
  StageSolver solver_;  // always first from label 0: any equilibrium is maximin here
  std::vector<double> payoffs_, mixed_;
};

}  // namespace nashgrid
