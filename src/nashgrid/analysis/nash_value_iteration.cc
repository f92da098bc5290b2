#include "nashgrid/analysis/nash_value_iteration.h"

#include <algorithm>
#include <cmath>

#include "nashgrid/core/error.h"

namespace nashgrid {

double nash_value_iteration_sweep(const StochasticGame& game, StageSolver& solver, std::vector<double>& q,
                                  std::vector<double>& values, StationaryPolicy& policy) {
  const int n = game.num_players();
  const double beta = game.discount();
  std::vector<int> num_actions(n);
  std::vector<double> v(n);
  double change = 0;
  for (StateId s = 0; s < game.num_states(); ++s) {
    if (game.is_terminal(s)) continue;
    const int J = game.num_joint_actions(s);
    double* qs = q.data() + game.joint_offset(s) * n;
    for (int j = 0; j < J; ++j) {
      double* row = qs + static_cast<std::size_t>(j) * n;
      std::fill(row, row + n, 0.0);
      for (const Transition& t : game.transitions(s, j)) {
        const OutcomeKind& k = game.outcome_kind(t.kind);
        const double* vn = values.data() + static_cast<std::size_t>(t.next) * n;
        for (int p = 0; p < n; ++p) row[p] += k.prob * (k.reward[p] + beta * vn[p]);
      }
    }
    for (int p = 0; p < n; ++p) num_actions[p] = game.num_actions(s, p);
    try {
      solver.solve(num_actions, std::span<const double>(qs, static_cast<std::size_t>(J) * n),
                   policy.state_strategies(s), v);
    } catch (const SolverError& e) {
      // Say where: the stage game can then be pulled out and reproduced on its own.
      throw SolverError("Nash value iteration, stage game of state " + game.state_label(s) + ": " + e.what());
    }
    double* vs = values.data() + static_cast<std::size_t>(s) * n;
    for (int p = 0; p < n; ++p) {
      change = std::max(change, std::abs(v[p] - vs[p]));
      vs[p] = v[p];
    }
  }
  return change;
}

NashValueIterationResult nash_value_iteration(const StochasticGame& game,
                                              const NashValueIterationOptions& options) {
  const int n = game.num_players();
  NashValueIterationResult r(game);
  r.q.assign(game.total_joint_actions() * n, 0.0);
  r.values.assign(static_cast<std::size_t>(game.num_states()) * n, 0.0);
  StageSolver solver(options.selection);
  for (r.iterations = 1; r.iterations <= options.max_iterations; ++r.iterations) {
    r.residual = nash_value_iteration_sweep(game, solver, r.q, r.values, r.policy);
    double scale = 1;
    for (double x : r.values) scale = std::max(scale, std::abs(x));
    if (r.residual <= options.tolerance * scale) {
      r.converged = true;
      break;
    }
  }
  if (!r.converged) r.iterations = options.max_iterations;
  return r;
}

}  // namespace nashgrid
