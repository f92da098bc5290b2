// Nash value iteration (Hu & Wellman 2003, "Nash Q-learning for general-sum stochastic
// games", JMLR 4, Sec. 3; the paper's eq. 3): Q^i(s,a) = r^i(s,a) + beta sum_s' p(s'|s,a)
// v^i(s'), v(s') the value of the stage equilibrium of Q(s') that a named selection rule
// picks, iterated to a fixed point. The sweeps go outwards from the terminal states, level by
// level (a state's level: the fewest steps to a terminal state), so values flow out in about
// one sweep where play heads for the goals; within a level the states are independent
// (Jacobi), which lets threads share a level and gives the same bits for any thread count.
// The plain sweep in state order (Gauss-Seidel) of the first version stays available.
//
// Unlike value iteration for one player, the map is not a contraction: the selected stage
// equilibrium may jump as Q changes, and a rule can cycle between equilibria forever. Every
// run therefore ends: at a fixed point (the largest value change within the tolerance), when
// the selected stage equilibria repeat a cycle of period >= 2 while the values make no
// progress (oscillation: the states that switch are reported), when the values make no
// progress over two blocks of sweeps without a cycle (a stall), or at a sweep budget.
#pragma once

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "nashgrid/analysis/stationary_policy.h"
#include "nashgrid/equilibrium/stage_solver.h"
#include "nashgrid/game/stochastic_game.h"

namespace nashgrid {

// What a run reports after each sweep (for progress lines); see NashValueIterationOptions.
struct NashValueIterationProgress {
  int sweep = 0;
  double residual = 0;
  int budget = 0;
};

struct NashValueIterationOptions {
  enum class Order {
    kAuto,    // kStates up to kAutoLevelStates states, kLevels above
    kLevels,  // outwards from the terminal states (plan_sweeps), threads within a level
    kStates,  // Gauss-Seidel in state order, one thread (the original sweep)
  };
  // Where several stationary points are self-consistent (ties between symmetric equilibria
  // off the path of play, as in states 6,8 of hu-wellman-gg1), the two orders may stop at
  // different ones, both exact equilibria; small games keep the original order so that their
  // analyses stay as they were.
  static constexpr StateId kAutoLevelStates = 100;
  SelectionRule selection;
  Order order = Order::kAuto;
  int threads = 1;           // kLevels: worker threads (0: all cores); the result does not depend on it
  bool keep_q = true;        // keep the double Q table in the result (kStates needs it)
  double tolerance = 1e-13;  // on the largest change of a value, relative to max(1, |v|)
  // Sweep budget; 0: sweep_budget(discount, tolerance).
  int max_iterations = 0;
  // Stop at a cycle of the selected stage equilibria without progress of the values.
  bool detect_oscillation = true;
  // Called after every sweep; returning false stops the run (NashValueIterationResult::kStopped).
  std::function<bool(const NashValueIterationProgress&)> on_sweep;
};

// The default budget: enough sweeps for a contraction of modulus beta to shrink an error of
// the value scale below the tolerance, twice over, plus 1000 for the values to spread from
// the terminal states: 2 ceil(ln(tol) / ln(beta)) + 1000 (6,956 at beta 0.99, tol 1e-13).
int sweep_budget(double discount, double tolerance);

// Stall: a run whose smallest largest-change over a block of B sweeps is at least half that of
// the block before stops (kStalled). B = max(100, ceil(ln 0.01 / ln beta)): sweeps on a fixed
// profile contract by beta each, so a run that settles shrinks its changes 100-fold per block.
int stall_block(double discount);

struct NashValueIterationResult {
  enum class Outcome {
    kConverged,    // a fixed point within the tolerance
    kOscillating,  // the selected stage equilibria cycle without progress of the values
    kStalled,      // the largest value change did not halve over a block of sweeps (stall_block)
    kBudget,       // the sweep budget ran out
    kStopped,      // on_sweep asked to stop
  };
  std::vector<double> q;       // q[(game.joint_offset(s) + joint) * n + player]
  std::vector<double> values;  // values[s * n + player], 0 at terminal states
  StationaryPolicy policy;     // the chosen stage equilibrium in every state
  int iterations = 0;          // sweeps over all states
  double residual = 0;         // largest value change in the last sweep
  bool converged = false;
  Outcome outcome = Outcome::kBudget;
  int budget = 0;  // the sweep budget this run had
  int period = 0;  // kOscillating: the cycle's length in sweeps; kStalled: the block (stall_block)
  std::vector<StateId> oscillating_states;  // kOscillating, kStalled: where the selected support switches
  // One sentence: "converged after K sweeps", "no stationary point after K sweeps; oscillates
  // (period P) in N states: 3,4 5,2 ...", "no fixed point within the budget of K sweeps ...".
  std::string describe(const StochasticGame& game) const;
  explicit NashValueIterationResult(const StochasticGame& g) : policy(g) {}
};

NashValueIterationResult nash_value_iteration(const StochasticGame& game,
                                              const NashValueIterationOptions& options);

// Bytes nash_value_iteration will allocate for this game (values, policy, Q if kept,
// oscillation tracking, the sweep plan), for refusing a game before allocating.
std::size_t nash_value_iteration_memory(const StochasticGame& game, const NashValueIterationOptions& options);

// The order of the level sweeps: non-terminal states by the fewest steps (under any joint
// actions) to a terminal state, ties in state order; states that reach no terminal state last.
struct SweepPlan {
  std::vector<StateId> order;
  std::vector<std::size_t> level_first;  // level l: order[level_first[l] .. level_first[l + 1])
  std::size_t unreachable = 0;           // states in the last level that reach no terminal state
};
SweepPlan plan_sweeps(const StochasticGame& game);

// One Gauss-Seidel sweep over all states (for benchmarks and for callers that iterate
// themselves); returns the largest value change. `q`, `values` and `policy` are updated.
double nash_value_iteration_sweep(const StochasticGame& game, StageSolver& solver, std::vector<double>& q,
                                  std::vector<double>& values, StationaryPolicy& policy);

}  // namespace nashgrid
