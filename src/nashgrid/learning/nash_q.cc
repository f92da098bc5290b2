#include "nashgrid/learning/nash_q.h"

namespace nashgrid {

NashQLearner::NashQLearner(const StochasticGame& game, const LearnerOptions& options)
    : JointActionLearner(game, options, PolicyLayout::kMarginals), solver_(options.selection) {}

void NashQLearner::solve_stage(StateId s, std::span<const double> q_s, std::span<double> policy,
                               std::span<double> values) {
  solver_.solve(num_actions(s), q_s, policy, values);
}

}  // namespace nashgrid
