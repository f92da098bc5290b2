#include "nashgrid/learning/foe_q.h"

#include "nashgrid/core/error.h"

namespace nashgrid {

FoeQLearner::FoeQLearner(const StochasticGame& game, const LearnerOptions& options)
    : JointActionLearner(game, options, PolicyLayout::kMarginals) {
  if (game.num_players() != 2)
    throw ModelError("Foe-Q (Minimax-Q) is defined for two players; this game has " +
                     std::to_string(game.num_players()));
}

void FoeQLearner::solve_stage(StateId s, std::span<const double> q_s, std::span<double> policy,
                              std::span<double> values) {
  auto na = num_actions(s);
  const int m0 = na[0], m1 = na[1];
  for (int i = 0; i < 2; ++i) {
    // Player i as the row player of the zero-sum game (Q^i, -Q^i).
    const int rows = i == 0 ? m0 : m1, cols = i == 0 ? m1 : m0;
    payoffs_.resize(static_cast<std::size_t>(rows * cols) * 2);
    mixed_.resize(static_cast<std::size_t>(rows + cols));
    for (int r = 0; r < rows; ++r)
      for (int c = 0; c < cols; ++c) {
        const int joint = i == 0 ? r * m1 + c : c * m1 + r;
        const double v = q_s[static_cast<std::size_t>(joint) * 2 + i];
        const std::size_t k = static_cast<std::size_t>(r * cols + c) * 2;
        payoffs_[k] = v;
        payoffs_[k + 1] = -v;
      }
    const int dims[2] = {rows, cols};
    double vals[2];
    solver_.solve(dims, payoffs_, mixed_, vals);
    values[i] = vals[0];
    double* out = policy.data() + (i == 0 ? 0 : m0);
    for (int a = 0; a < rows; ++a) out[a] = mixed_[a];
  }
}

}  // namespace nashgrid
