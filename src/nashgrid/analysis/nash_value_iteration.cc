#include "nashgrid/analysis/nash_value_iteration.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <memory>

#include "nashgrid/analysis/distributed_sweep.h"
#include "nashgrid/analysis/parallel.h"
#include "nashgrid/core/error.h"
#include "nashgrid/core/random.h"

namespace nashgrid {
namespace {

// Which actions each player's selected strategy in s uses: the identity of the selected
// stage equilibrium, up to the (continuous) probabilities.
std::uint64_t support_code(std::span<const double> strategies, const StochasticGame& game, StateId s) {
  std::uint64_t code = 0x51ed27f3a1c4b9d5ULL;
  std::size_t k = 0;
  for (int p = 0; p < game.num_players(); ++p) {
    std::uint64_t bits = 0;
    const int m = game.num_actions(s, p);
    for (int a = 0; a < m; ++a, ++k)
      if (strategies[k] > 1e-9) bits |= std::uint64_t{1} << (a % 64);
    code = mix64(code ^ (bits + static_cast<std::uint64_t>(p) * 0x9e3779b97f4a7c15ULL));
  }
  return code;
}

// Solves the stage games of all non-terminal states in order (Gauss-Seidel). With `codes`,
// also keeps codes[s] = support_code of the state's selection, xor-ing every change of
// mix64(s ^ code) into `hash` and noting the sweep in last_change[s].
double sweep_states(const StochasticGame& game, StageSolver& solver, std::vector<double>& q,
                    std::vector<double>& values, StationaryPolicy& policy, std::vector<std::uint64_t>* codes,
                    std::vector<int>* last_change, std::uint64_t* hash, int sweep) {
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
    if (codes) {
      const std::uint64_t c = support_code(policy.state_strategies(s), game, s);
      std::uint64_t& old = (*codes)[s];
      if (c != old) {
        const auto key = static_cast<std::uint64_t>(s) * 0x2545f4914f6cdd1dULL;
        *hash ^= mix64(key ^ old) ^ mix64(key ^ c);
        old = c;
        (*last_change)[s] = sweep;
      }
    }
  }
  return change;
}

// One sweep level by level: within a level every state reads the values of the previous
// sweep for its own level and the ones above (Jacobi), and this sweep's values of the levels
// below (Gauss-Seidel); the level's new values are committed when the whole level is done.
// So no state's result depends on which thread computed it or when: the same bits for any
// number of threads.
class LevelSweeper {
 public:
  LevelSweeper(const StochasticGame& game, const SweepPlan& plan, const SelectionRule& rule, int threads,
               bool keep_q)
      : game_(game), plan_(plan), pool_(threads), keep_q_(keep_q), share_(game) {
    const int n = game.num_players();
    std::size_t widest = 0;
    for (std::size_t l = 0; l + 1 < plan.level_first.size(); ++l)
      widest = std::max(widest, plan.level_first[l + 1] - plan.level_first[l]);
    fresh_.assign(widest * n, 0.0);
    int max_joint = 1;
    for (StateId s = 0; s < game.num_states(); ++s)
      max_joint = std::max(max_joint, game.num_joint_actions(s));
    workers_.resize(pool_.size());
    for (auto& w : workers_) {
      w.solver = StageSolver(rule);
      w.q.assign(static_cast<std::size_t>(max_joint) * n, 0.0);
      w.num_actions.assign(n, 0);
      w.v.assign(n, 0.0);
    }
  }

  double sweep(std::vector<double>& q, std::vector<double>& values, StationaryPolicy& policy,
               std::vector<std::uint64_t>* codes, std::vector<int>* last_change, std::uint64_t* hash,
               int sweep) {
    const int n = game_.num_players();
    const double beta = game_.discount();
    for (auto& w : workers_) w.change = 0, w.hash = 0;
    for (std::size_t l = 0; l + 1 < plan_.level_first.size(); ++l) {
      const std::size_t b = plan_.level_first[l], e = plan_.level_first[l + 1];
      const std::size_t first = share_.part(e - b).first;  // under mpirun: this rank's block
      pool_.run(share_.part(e - b).second - first, 64, [&](std::size_t lo, std::size_t hi, int wi) {
        Worker& w = workers_[wi];
        for (std::size_t k = first + lo; k < first + hi; ++k) {
          const StateId s = plan_.order[b + k];
          const int J = game_.num_joint_actions(s);
          double* qs = keep_q_ ? q.data() + game_.joint_offset(s) * n : w.q.data();
          for (int j = 0; j < J; ++j) {
            double* row = qs + static_cast<std::size_t>(j) * n;
            std::fill(row, row + n, 0.0);
            for (const Transition& t : game_.transitions(s, j)) {
              const OutcomeKind& kind = game_.outcome_kind(t.kind);
              const double* vn = values.data() + static_cast<std::size_t>(t.next) * n;
              for (int p = 0; p < n; ++p) row[p] += kind.prob * (kind.reward[p] + beta * vn[p]);
            }
          }
          for (int p = 0; p < n; ++p) w.num_actions[p] = game_.num_actions(s, p);
          try {
            w.solver.solve(w.num_actions, std::span<const double>(qs, static_cast<std::size_t>(J) * n),
                           policy.state_strategies(s), w.v);
          } catch (const SolverError& err) {
            throw SolverError("Nash value iteration, stage game of state " + game_.state_label(s) + ": " +
                              err.what());
          }
          std::copy(w.v.begin(), w.v.end(), fresh_.begin() + static_cast<std::ptrdiff_t>(k * n));
          if (codes) {
            const std::uint64_t c = support_code(policy.state_strategies(s), game_, s);
            std::uint64_t& old = (*codes)[s];
            if (c != old) {
              const auto key = static_cast<std::uint64_t>(s) * 0x2545f4914f6cdd1dULL;
              w.hash ^= mix64(key ^ old) ^ mix64(key ^ c);
              old = c;
              (*last_change)[s] = sweep;
            }
          }
        }
      });
      // The states the other ranks solved: their values and selections, and their supports
      // into the oscillation hash.
      share_.exchange(std::span<const StateId>(plan_.order).subspan(b, e - b), fresh_, policy,
                      [&](std::size_t k) {
                        const StateId s = plan_.order[b + k];
                        if (!codes) return;
                        const std::uint64_t c = support_code(policy.state_strategies(s), game_, s);
                        std::uint64_t& old = (*codes)[s];
                        if (c != old) {
                          const auto key = static_cast<std::uint64_t>(s) * 0x2545f4914f6cdd1dULL;
                          workers_[0].hash ^= mix64(key ^ old) ^ mix64(key ^ c);
                          old = c;
                          (*last_change)[s] = sweep;
                        }
                      });
      pool_.run(e - b, 4096, [&](std::size_t lo, std::size_t hi, int wi) {
        Worker& w = workers_[wi];
        for (std::size_t k = lo; k < hi; ++k) {
          double* vs = values.data() + static_cast<std::size_t>(plan_.order[b + k]) * n;
          const double* f = fresh_.data() + k * n;
          for (int p = 0; p < n; ++p) {
            w.change = std::max(w.change, std::abs(f[p] - vs[p]));
            vs[p] = f[p];
          }
        }
      });
    }
    double change = 0;
    for (const auto& w : workers_) {
      change = std::max(change, w.change);
      if (hash) *hash ^= w.hash;
    }
    return change;
  }
  // Under mpirun: the Q rows of every state from the rank that solved it.
  void gather_q(std::vector<double>& q) { share_.gather_q(plan_.order, plan_.level_first, q); }

 private:
  struct alignas(64) Worker {
    StageSolver solver;
    std::vector<double> q, v;
    std::vector<int> num_actions;
    double change = 0;
    std::uint64_t hash = 0;
  };
  const StochasticGame& game_;
  const SweepPlan& plan_;
  ThreadPool pool_;
  bool keep_q_;
  std::vector<double> fresh_;
  std::vector<Worker> workers_;
  LevelExchange share_;
};

// Oscillation: the sweep hashes of the last L + p sweeps repeat with period p >= 2 (not
// constant), L = max(4p, 100), and the largest value change of the last period is at least
// half that of the period L sweeps before. A converging run with a fixed or slowly settling
// selection shrinks its changes by at least beta per sweep (Gauss-Seidel on a fixed profile
// is a beta-contraction), i.e. by 0.37 over 100 sweeps at beta 0.99, so it is not flagged.
class OscillationDetector {
 public:
  static constexpr int kMaxPeriod = 64;
  static constexpr int kRing = 512;  // > max window L + p + 1 = 4 * 64 + 64 + 1

  void add(int sweep, std::uint64_t hash, double residual) {
    hash_[sweep % kRing] = hash;
    residual_[sweep % kRing] = residual;
  }
  // Returns the period of a cycle without progress ending at `sweep`, or 0.
  int check(int sweep) const {
    if (sweep < 2 || h(sweep) == h(sweep - 1)) return 0;
    for (int p = 2; p <= kMaxPeriod; ++p) {
      const int L = window(p);
      if (sweep - L - p < 1) break;
      if (h(sweep) != h(sweep - p)) continue;
      bool periodic = true;
      for (int i = 1; i < L && periodic; ++i) periodic = h(sweep - i) == h(sweep - i - p);
      if (!periodic) continue;
      double recent = 0, before = 0;
      for (int i = 0; i < p; ++i) {
        recent = std::max(recent, r(sweep - i));
        before = std::max(before, r(sweep - L - i));
      }
      if (recent >= 0.5 * before) return p;
    }
    return 0;
  }
  static int window(int p) { return std::max(4 * p, 100); }

 private:
  std::uint64_t h(int k) const { return hash_[k % kRing]; }
  double r(int k) const { return residual_[k % kRing]; }
  std::array<std::uint64_t, kRing> hash_{};
  std::array<double, kRing> residual_{};
};

}  // namespace

// ---- level plan ----
// Non-terminal states by their distance (fewest steps under any joint actions) to a terminal
// state, found by breadth-first search backwards from the terminal states; ties in state
// order; states from which no terminal state can be reached come last, in state order.
SweepPlan plan_sweeps(const StochasticGame& game) {
  const StateId S = game.num_states();
  std::vector<std::uint32_t> first(static_cast<std::size_t>(S) + 1, 0);
  std::vector<StateId> nexts;
  auto successors = [&](StateId s, std::vector<StateId>& out) {
    out.clear();
    for (int j = 0; j < game.num_joint_actions(s); ++j)
      for (const Transition& t : game.transitions(s, j))
        if (t.next != s) out.push_back(t.next);
    std::sort(out.begin(), out.end());
    out.erase(std::unique(out.begin(), out.end()), out.end());
  };
  for (StateId s = 0; s < S; ++s) {
    if (game.is_terminal(s)) continue;
    successors(s, nexts);
    for (StateId t : nexts) ++first[static_cast<std::size_t>(t) + 1];
  }
  for (StateId s = 0; s < S; ++s) first[static_cast<std::size_t>(s) + 1] += first[s];
  std::vector<StateId> preds(first.back());
  {
    std::vector<std::uint32_t> fill(first.begin(), first.end() - 1);
    for (StateId s = 0; s < S; ++s) {
      if (game.is_terminal(s)) continue;
      successors(s, nexts);
      for (StateId t : nexts) preds[fill[t]++] = s;
    }
  }
  std::vector<int> dist(S, -1);
  std::vector<StateId> queue;
  queue.reserve(S);
  for (StateId s = 0; s < S; ++s)
    if (game.is_terminal(s)) {
      dist[s] = 0;
      queue.push_back(s);
    }
  for (std::size_t head = 0; head < queue.size(); ++head) {
    const StateId t = queue[head];
    for (std::uint32_t k = first[t]; k < first[static_cast<std::size_t>(t) + 1]; ++k) {
      const StateId s = preds[k];
      if (dist[s] < 0) {
        dist[s] = dist[t] + 1;
        queue.push_back(s);
      }
    }
  }
  SweepPlan plan;
  int max_level = 0;
  for (StateId s = 0; s < S; ++s) max_level = std::max(max_level, dist[s]);
  std::vector<std::size_t> count(static_cast<std::size_t>(max_level) + 2, 0);
  for (StateId s = 0; s < S; ++s)
    if (!game.is_terminal(s)) ++count[dist[s] < 0 ? max_level + 1 : dist[s]];
  plan.level_first.push_back(0);
  for (int l = 1; l <= max_level + 1; ++l)
    if (count[l] > 0) plan.level_first.push_back(plan.level_first.back() + count[l]);
  std::vector<std::size_t> at(static_cast<std::size_t>(max_level) + 2, 0);
  for (int l = 1, k = 0; l <= max_level + 1; ++l)
    if (count[l] > 0) at[l] = plan.level_first[k++];
  plan.order.resize(plan.level_first.back());
  for (StateId s = 0; s < S; ++s)
    if (!game.is_terminal(s)) plan.order[at[dist[s] < 0 ? max_level + 1 : dist[s]]++] = s;
  plan.unreachable = count[max_level + 1];
  return plan;
}

int stall_block(double discount) {
  if (!(discount > 0) || !(discount < 1)) return 100;
  return std::max(100, static_cast<int>(std::ceil(std::log(0.01) / std::log(discount))));
}

int sweep_budget(double discount, double tolerance) {
  if (!(discount > 0) || !(tolerance > 0) || tolerance >= 1) return 1000;
  if (discount >= 1) return 1000000;
  const double k = std::ceil(std::log(tolerance) / std::log(discount));
  return static_cast<int>(std::min(2 * k + 1000, 1e9));
}

double nash_value_iteration_sweep(const StochasticGame& game, StageSolver& solver, std::vector<double>& q,
                                  std::vector<double>& values, StationaryPolicy& policy) {
  return sweep_states(game, solver, q, values, policy, nullptr, nullptr, nullptr, 0);
}

std::size_t nash_value_iteration_memory(const StochasticGame& game,
                                        const NashValueIterationOptions& options) {
  const auto S = static_cast<std::size_t>(game.num_states());
  const auto n = static_cast<std::size_t>(game.num_players());
  std::size_t actions = 0;
  for (StateId s = 0; s < game.num_states(); ++s)
    for (int p = 0; p < game.num_players(); ++p) actions += static_cast<std::size_t>(game.num_actions(s, p));
  std::size_t bytes = S * n * 8                         // values
                      + (S * n + 1) * 8 + actions * 8;  // the policy
  if (options.keep_q) bytes += game.total_joint_actions() * n * 8;
  if (options.detect_oscillation) bytes += S * (8 + 4);
  if (options.order == NashValueIterationOptions::Order::kLevels ||
      (options.order == NashValueIterationOptions::Order::kAuto &&
       game.num_states() > NashValueIterationOptions::kAutoLevelStates))
    bytes += S * 4 * 3 + game.num_transitions() * 4;  // plan, distances, predecessors (at most)
  return bytes;
}

NashValueIterationResult nash_value_iteration(const StochasticGame& game,
                                              const NashValueIterationOptions& options) {
  using Outcome = NashValueIterationResult::Outcome;
  const int n = game.num_players();
  NashValueIterationResult r(game);
  if (options.keep_q) r.q.assign(game.total_joint_actions() * n, 0.0);
  r.values.assign(static_cast<std::size_t>(game.num_states()) * n, 0.0);
  r.budget =
      options.max_iterations > 0 ? options.max_iterations : sweep_budget(game.discount(), options.tolerance);
  std::vector<std::uint64_t> codes;
  std::vector<int> last_change;
  std::uint64_t hash = 0;
  auto detector = std::make_unique<OscillationDetector>();
  if (options.detect_oscillation) {
    codes.assign(game.num_states(), 0);
    last_change.assign(game.num_states(), 0);
  }
  std::unique_ptr<StageSolver> solver;
  std::unique_ptr<SweepPlan> plan;
  std::unique_ptr<LevelSweeper> sweeper;
  const bool by_states = options.order == NashValueIterationOptions::Order::kStates ||
                         (options.order == NashValueIterationOptions::Order::kAuto &&
                          game.num_states() <= NashValueIterationOptions::kAutoLevelStates);
  if (by_states && !options.keep_q) r.q.assign(game.total_joint_actions() * n, 0.0);
  if (by_states) {
    solver = std::make_unique<StageSolver>(options.selection);
  } else {
    plan = std::make_unique<SweepPlan>(plan_sweeps(game));
    // Threads only pay on games of some size; the result does not depend on their number.
    int threads = options.threads > 0 ? options.threads : default_thread_count();
    if (game.num_states() < 4096) threads = 1;
    sweeper = std::make_unique<LevelSweeper>(game, *plan, options.selection, threads, options.keep_q);
  }
  r.outcome = Outcome::kBudget;
  const int block = stall_block(game.discount());
  double block_min = 0, previous_block_min = -1;
  for (r.iterations = 1; r.iterations <= r.budget; ++r.iterations) {
    auto* c = options.detect_oscillation ? &codes : nullptr;
    auto* lc = options.detect_oscillation ? &last_change : nullptr;
    auto* h = options.detect_oscillation ? &hash : nullptr;
    r.residual = sweeper ? sweeper->sweep(r.q, r.values, r.policy, c, lc, h, r.iterations)
                         : sweep_states(game, *solver, r.q, r.values, r.policy, c, lc, h, r.iterations);
    double scale = 1;
    for (double x : r.values) scale = std::max(scale, std::abs(x));
    if (r.residual <= options.tolerance * scale) {
      r.converged = true;
      r.outcome = Outcome::kConverged;
      break;
    }
    if (options.on_sweep && !options.on_sweep({r.iterations, r.residual, r.budget})) {
      r.outcome = Outcome::kStopped;
      break;
    }
    if (options.detect_oscillation) {
      detector->add(r.iterations, hash, r.residual);
      if (int p = detector->check(r.iterations)) {
        r.outcome = Outcome::kOscillating;
        r.period = p;
        const int since = r.iterations - OscillationDetector::window(p) - p;
        for (StateId s = 0; s < game.num_states(); ++s)
          if (!game.is_terminal(s) && last_change[s] > since) r.oscillating_states.push_back(s);
        break;
      }
      block_min = (r.iterations - 1) % block == 0 ? r.residual : std::min(block_min, r.residual);
      if (r.iterations % block == 0) {
        if (previous_block_min >= 0 && block_min >= 0.5 * previous_block_min) {
          r.outcome = Outcome::kStalled;
          r.period = block;
          const int since = r.iterations - 2 * block;
          for (StateId s = 0; s < game.num_states(); ++s)
            if (!game.is_terminal(s) && last_change[s] > since) r.oscillating_states.push_back(s);
          break;
        }
        previous_block_min = block_min;
      }
    }
  }
  if (r.iterations > r.budget) r.iterations = r.budget;
  if (sweeper && options.keep_q) sweeper->gather_q(r.q);
  return r;
}

namespace {
std::string g3(double x) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.3g", x);
  return buf;
}
}  // namespace

std::string NashValueIterationResult::describe(const StochasticGame& game) const {
  switch (outcome) {
    case Outcome::kConverged:
      return "converged after " + std::to_string(iterations) + " sweeps (residual " + g3(residual) + ")";
    case Outcome::kOscillating: {
      std::string where;
      const std::size_t shown = std::min<std::size_t>(oscillating_states.size(), 12);
      for (std::size_t k = 0; k < shown; ++k) where += " " + game.state_label(oscillating_states[k]);
      if (shown < oscillating_states.size()) where += " ...";
      return "no stationary point after " + std::to_string(iterations) +
             " sweeps: the selected stage equilibria cycle with period " + std::to_string(period) +
             " without progress of the values (residual " + g3(residual) + "); they switch in " +
             std::to_string(oscillating_states.size()) +
             (oscillating_states.size() == 1 ? " state:" : " states:") + where;
    }
    case Outcome::kStalled: {
      std::string where;
      const std::size_t shown = std::min<std::size_t>(oscillating_states.size(), 12);
      for (std::size_t k = 0; k < shown; ++k) where += " " + game.state_label(oscillating_states[k]);
      if (shown < oscillating_states.size()) where += " ...";
      return "no stationary point after " + std::to_string(iterations) +
             " sweeps: the values make no progress (the largest change per sweep, " + g3(residual) +
             " in the last, did not halve from one block of " + std::to_string(period) +
             " sweeps to the next), and the selected stage equilibria change without a cycle of period up to "
             "64; " +
             (oscillating_states.empty()
                  ? std::string("their supports stay the same (mixed strategies move)")
                  : "they switch in " + std::to_string(oscillating_states.size()) +
                        (oscillating_states.size() == 1 ? " state:" : " states:") + where);
    }
    case Outcome::kBudget:
      return "no fixed point within the budget of " + std::to_string(budget) + " sweeps (residual " +
             g3(residual) + ")";
    case Outcome::kStopped:
      break;
  }
  return "stopped after " + std::to_string(iterations) + " sweeps (residual " + g3(residual) + ")";
}

}  // namespace nashgrid
