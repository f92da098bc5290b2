#include "nashgrid/learning/foe_q.h"

namespace nashgrid {

FoeQLearner::FoeQLearner(const StochasticGame& game, const LearnerOptions& options)
    : JointActionLearner(game, options, PolicyLayout::kMarginals) {}

void FoeQLearner::solve_stage(StateId s, std::span<const double> q_s, std::span<double> policy,
                              std::span<double> values) {
  auto na = num_actions(s);
  const int n = static_cast<int>(n_);
  std::size_t first = 0;  // player i's strategy in `policy`
  for (int i = 0; i < n; ++i) {
    // Player i as the row player of the zero-sum game (Q^i, -Q^i) against the coalition.
    const int rows = na[i];
    int cols = 1;
    for (int p = 0; p < n; ++p) cols *= p == i ? 1 : na[p];
    payoffs_.resize(static_cast<std::size_t>(rows) * cols * 2);
    mixed_.resize(static_cast<std::size_t>(rows + cols));
    // Joint actions are row-major, player 0 most significant; the coalition's are the same
    // with player i left out.
    for (int r = 0; r < rows; ++r)
      for (int c = 0; c < cols; ++c) {
        int joint = 0, rest = c, weight = cols;
        for (int p = 0; p < n; ++p) {
          int a = r;
          if (p != i) {
            weight /= na[p];
            a = rest / weight;
            rest %= weight;
          }
          joint = joint * na[p] + a;
        }
        const double v = q_s[static_cast<std::size_t>(joint) * n_ + static_cast<std::size_t>(i)];
        const std::size_t k = (static_cast<std::size_t>(r) * cols + c) * 2;
        payoffs_[k] = v;
        payoffs_[k + 1] = -v;
      }
    const int dims[2] = {rows, cols};
    double vals[2];
    solver_.solve(dims, payoffs_, mixed_, vals);
    values[i] = vals[0];
    for (int a = 0; a < rows; ++a) policy[first + a] = mixed_[a];
    first += static_cast<std::size_t>(rows);
  }
}

}  // namespace nashgrid
