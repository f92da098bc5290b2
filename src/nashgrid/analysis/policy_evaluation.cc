#include "nashgrid/analysis/policy_evaluation.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <string>

#include "nashgrid/analysis/exact_linear.h"
#include "nashgrid/core/error.h"

namespace nashgrid {

std::vector<double> evaluate_policy(const StochasticGame& game, const StationaryPolicy& policy) {
  const int n = game.num_players();
  const StateId S = game.num_states();
  const double beta = game.discount();
  std::vector<double> v(static_cast<std::size_t>(S) * n, 0.0), acc(n);
  double scale = 1;
  for (std::size_t k = 0; k < game.num_outcome_kinds(); ++k)
    for (double r : game.outcome_kind(static_cast<std::uint32_t>(k)).reward)
      scale = std::max(scale, std::abs(r));
  scale /= (1 - beta);
  // Gauss-Seidel: converges at least as fast as the beta-contraction of plain iteration.
  for (int it = 0; it < 100000; ++it) {
    double change = 0;
    for (StateId s = 0; s < S; ++s) {
      if (game.is_terminal(s)) continue;
      std::fill(acc.begin(), acc.end(), 0.0);
      const int J = game.num_joint_actions(s);
      for (int j = 0; j < J; ++j) {
        double pj = policy.joint_probability(game, s, j);
        if (pj == 0) continue;
        for (const Transition& t : game.transitions(s, j)) {
          const OutcomeKind& k = game.outcome_kind(t.kind);
          double w = pj * k.prob;
          for (int p = 0; p < n; ++p)
            acc[p] += w * (k.reward[p] + beta * v[static_cast<std::size_t>(t.next) * n + p]);
        }
      }
      for (int p = 0; p < n; ++p) {
        double& cur = v[static_cast<std::size_t>(s) * n + p];
        change = std::max(change, std::abs(acc[p] - cur));
        cur = acc[p];
      }
    }
    if (change <= 1e-14 * scale) break;
  }
  return v;
}

namespace {

// Tarjan's strongly connected components, iteratively; components come out sinks first.
std::vector<std::vector<StateId>> components(const std::vector<std::vector<StateId>>& adj) {
  const auto N = static_cast<StateId>(adj.size());
  std::vector<int> index(N, -1), low(N, 0);
  std::vector<char> on_stack(N, 0);
  std::vector<StateId> stack;
  std::vector<std::vector<StateId>> out;
  int counter = 0;
  std::vector<std::pair<StateId, std::size_t>> call;
  for (StateId root = 0; root < N; ++root) {
    if (index[root] >= 0) continue;
    call.push_back({root, 0});
    while (!call.empty()) {
      auto& [v, next] = call.back();
      if (next == 0 && index[v] < 0) {
        index[v] = low[v] = counter++;
        stack.push_back(v);
        on_stack[v] = 1;
      }
      if (next < adj[v].size()) {
        StateId w = adj[v][next++];
        if (index[w] < 0) {
          call.push_back({w, 0});
        } else if (on_stack[w]) {
          low[v] = std::min(low[v], index[w]);
        }
        continue;
      }
      if (low[v] == index[v]) {
        std::vector<StateId> comp;
        StateId w;
        do {
          w = stack.back();
          stack.pop_back();
          on_stack[w] = 0;
          comp.push_back(w);
        } while (w != v);
        out.push_back(std::move(comp));
      }
      StateId done = v;
      call.pop_back();
      if (!call.empty()) low[call.back().first] = std::min(low[call.back().first], low[done]);
    }
  }
  return out;
}

}  // namespace

std::vector<Rational> evaluate_policy_exact(const StochasticGame& game, const ExactPolicy& policy,
                                            int max_block) {
  const int n = game.num_players();
  const StateId S = game.num_states();
  const Rational& beta = game.discount_exact();
  // The profile's Markov chain: expected reward and successor distribution per state.
  std::vector<std::vector<Rational>> reward(S, std::vector<Rational>(n));
  std::vector<std::map<StateId, Rational>> succ(S);
  std::vector<std::vector<StateId>> adj(S);
  for (StateId s = 0; s < S; ++s) {
    if (game.is_terminal(s)) continue;
    const int J = game.num_joint_actions(s);
    for (int j = 0; j < J; ++j) {
      Rational pj = policy.joint_probability(game, s, j);
      if (sgn(pj) == 0) continue;
      for (const Transition& t : game.transitions(s, j)) {
        const OutcomeKind& k = game.outcome_kind(t.kind);
        Rational w = pj * k.prob_exact;
        for (int p = 0; p < n; ++p) reward[s][p] += w * k.reward_exact[p];
        if (!game.is_terminal(t.next)) succ[s][t.next] += w;
      }
    }
    for (auto& [t, w] : succ[s]) adj[s].push_back(t);
  }
  std::vector<Rational> v(static_cast<std::size_t>(S) * n);
  std::vector<int> local(S, -1);
  for (const auto& comp : components(adj)) {
    if (game.is_terminal(comp[0])) continue;
    const int m = static_cast<int>(comp.size());
    if (m > max_block)
      throw ModelError("exact evaluation: a strongly connected block of " + std::to_string(m) +
                       " states exceeds the limit of " + std::to_string(max_block));
    for (int i = 0; i < m; ++i) local[comp[i]] = i;
    std::vector<Rational> A(static_cast<std::size_t>(m) * m), B(static_cast<std::size_t>(m) * n);
    for (int i = 0; i < m; ++i) {
      StateId s = comp[i];
      A[static_cast<std::size_t>(i) * m + i] += 1;
      for (int p = 0; p < n; ++p) B[static_cast<std::size_t>(i) * n + p] = reward[s][p];
      for (const auto& [t, w] : succ[s]) {
        if (local[t] >= 0) {
          A[static_cast<std::size_t>(i) * m + local[t]] -= beta * w;
        } else {  // already solved: a later block in topological order
          for (int p = 0; p < n; ++p)
            B[static_cast<std::size_t>(i) * n + p] += beta * w * v[static_cast<std::size_t>(t) * n + p];
        }
      }
    }
    auto x = solve_exact(std::move(A), std::move(B), m, n);
    if (!x) throw ModelError("exact evaluation: singular system (discount must be below 1)");
    for (int i = 0; i < m; ++i)
      for (int p = 0; p < n; ++p)
        v[static_cast<std::size_t>(comp[i]) * n + p] = (*x)[static_cast<std::size_t>(i) * n + p];
    for (int i = 0; i < m; ++i) local[comp[i]] = -1;
  }
  return v;
}

std::vector<Rational> state_q_exact(const StochasticGame& game, StateId s,
                                    const std::vector<Rational>& values) {
  const int n = game.num_players();
  const int J = game.num_joint_actions(s);
  const Rational& beta = game.discount_exact();
  std::vector<Rational> q(static_cast<std::size_t>(J) * n);
  for (int j = 0; j < J; ++j)
    for (const Transition& t : game.transitions(s, j)) {
      const OutcomeKind& k = game.outcome_kind(t.kind);
      for (int p = 0; p < n; ++p)
        q[static_cast<std::size_t>(j) * n + p] +=
            k.prob_exact * (k.reward_exact[p] + beta * values[static_cast<std::size_t>(t.next) * n + p]);
    }
  return q;
}

std::vector<double> state_q(const StochasticGame& game, StateId s, const std::vector<double>& values) {
  const int n = game.num_players();
  const int J = game.num_joint_actions(s);
  const double beta = game.discount();
  std::vector<double> q(static_cast<std::size_t>(J) * n, 0.0);
  for (int j = 0; j < J; ++j)
    for (const Transition& t : game.transitions(s, j)) {
      const OutcomeKind& k = game.outcome_kind(t.kind);
      for (int p = 0; p < n; ++p)
        q[static_cast<std::size_t>(j) * n + p] +=
            k.prob * (k.reward[p] + beta * values[static_cast<std::size_t>(t.next) * n + p]);
    }
  return q;
}

std::vector<Rational> q_from_values_exact(const StochasticGame& game, const std::vector<Rational>& values) {
  std::vector<Rational> q;
  q.reserve(game.total_joint_actions() * game.num_players());
  for (StateId s = 0; s < game.num_states(); ++s)
    for (auto& x : state_q_exact(game, s, values)) q.push_back(std::move(x));
  return q;
}

std::vector<double> q_from_values(const StochasticGame& game, const std::vector<double>& values) {
  std::vector<double> q;
  q.reserve(game.total_joint_actions() * game.num_players());
  for (StateId s = 0; s < game.num_states(); ++s)
    for (double x : state_q(game, s, values)) q.push_back(x);
  return q;
}

}  // namespace nashgrid
