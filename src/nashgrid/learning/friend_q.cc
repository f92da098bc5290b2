#include "nashgrid/learning/friend_q.h"

#include <algorithm>

namespace nashgrid {

FriendQLearner::FriendQLearner(const StochasticGame& game, const LearnerOptions& options)
    : JointActionLearner(game, options, PolicyLayout::kMarginals) {}

void FriendQLearner::solve_stage(StateId s, std::span<const double> q_s, std::span<double> policy,
                                 std::span<double> values) {
  const int joints = game_->num_joint_actions(s);
  auto na = num_actions(s);
  std::fill(policy.begin(), policy.end(), 0.0);
  std::size_t first = 0;
  for (std::size_t i = 0; i < n_; ++i) {
    int best = 0;
    for (int a = 1; a < joints; ++a)
      if (q_s[a * n_ + i] > q_s[best * n_ + i]) best = a;
    values[i] = q_s[best * n_ + i];
    policy[first + local_action(*game_, s, best, static_cast<int>(i))] = 1.0;
    first += na[i];
  }
}

}  // namespace nashgrid
