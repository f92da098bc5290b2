#include "nashgrid/learning/ce_q.h"

#include <algorithm>

namespace nashgrid {

CeQLearner::CeQLearner(const StochasticGame& game, const LearnerOptions& options, CeObjective objective)
    : JointActionLearner(
          game, options,
          objective == CeObjective::kLibertarian ? PolicyLayout::kJointPerPlayer : PolicyLayout::kJoint),
      objective_(objective) {}

void CeQLearner::solve_stage(StateId s, std::span<const double> q_s, std::span<double> policy,
                             std::span<double> values) {
  auto na = num_actions(s);
  if (stage_.num_actions() != std::vector<int>(na.begin(), na.end()))
    stage_ = NormalFormGame<double>(std::vector<int>(na.begin(), na.end()));
  std::copy(q_s.begin(), q_s.end(), stage_.payoffs().begin());
  const std::size_t joints = stage_.num_profiles();
  const int rounds = objective_ == CeObjective::kLibertarian ? static_cast<int>(n_) : 1;
  for (int k = 0; k < rounds; ++k) {
    auto sigma = correlated_equilibrium(stage_, objective_, k);
    std::copy(sigma.begin(), sigma.end(), policy.begin() + static_cast<long>(k * joints));
    // Player j's value under the distribution it uses: the shared one, or its own (l).
    for (std::size_t j = 0; j < n_; ++j) {
      if (rounds > 1 && static_cast<int>(j) != k) continue;
      double v = 0;
      for (std::size_t a = 0; a < joints; ++a) v += sigma[a] * q_s[a * n_ + j];
      values[j] = v;
    }
  }
}

}  // namespace nashgrid
