// Nash value iteration (Hu & Wellman 2003, "Nash Q-learning for general-sum stochastic
// games", JMLR 4, Sec. 3; the paper's eq. 3): Q^i(s,a) = r^i(s,a) + beta sum_s' p(s'|s,a)
// v^i(s'), v(s') the value of the stage equilibrium of Q(s') that a named selection rule
// picks, iterated (Gauss-Seidel, states in order) to a fixed point.
#pragma once

#include <vector>

#include "nashgrid/analysis/stationary_policy.h"
#include "nashgrid/equilibrium/stage_solver.h"
#include "nashgrid/game/stochastic_game.h"

namespace nashgrid {

struct NashValueIterationOptions {
  SelectionRule selection;
  double tolerance = 1e-13;  // on the largest change of a value, relative to max(1, |v|)
  int max_iterations = 1000000;
};

struct NashValueIterationResult {
  std::vector<double> q;       // q[(game.joint_offset(s) + joint) * n + player]
  std::vector<double> values;  // values[s * n + player], 0 at terminal states
  StationaryPolicy policy;     // the chosen stage equilibrium in every state
  int iterations = 0;          // sweeps over all states
  double residual = 0;         // largest value change in the last sweep
  bool converged = false;
  explicit NashValueIterationResult(const StochasticGame& g) : policy(g) {}
};

NashValueIterationResult nash_value_iteration(const StochasticGame& game,
                                              const NashValueIterationOptions& options);

// One Gauss-Seidel sweep over all states (for benchmarks and for callers that iterate
// themselves); returns the largest value change. `q`, `values` and `policy` are updated.
double nash_value_iteration_sweep(const StochasticGame& game, StageSolver& solver, std::vector<double>& q,
                                  std::vector<double>& values, StationaryPolicy& policy);

}  // namespace nashgrid
