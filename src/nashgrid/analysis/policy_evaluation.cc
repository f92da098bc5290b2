#include "nashgrid/analysis/policy_evaluation.h"

#include <algorithm>
#include <cmath>
#include <span>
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

// A directed graph on states in compressed rows: the successors of s are
// next[first[s] .. first[s + 1]).
struct Csr {
  std::vector<std::size_t> first;
  std::vector<StateId> next;
  std::span<const StateId> of(StateId s) const {
    return {next.data() + first[s], next.data() + first[s + 1]};
  }
};

// Tarjan's strongly connected components, iteratively; components come out sinks first, as
// runs of `order` delimited by `comp_first`.
void components(const Csr& g, StateId N, std::vector<StateId>& order, std::vector<std::size_t>& comp_first) {
  std::vector<int> index(N, -1), low(N, 0);
  std::vector<char> on_stack(N, 0);
  std::vector<StateId> stack;
  order.clear();
  order.reserve(N);
  comp_first.assign(1, 0);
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
      auto succ = g.of(v);
      if (next < succ.size()) {
        StateId w = succ[next++];
        if (index[w] < 0) {
          call.push_back({w, 0});
        } else if (on_stack[w]) {
          low[v] = std::min(low[v], index[w]);
        }
        continue;
      }
      if (low[v] == index[v]) {
        StateId w;
        do {
          w = stack.back();
          stack.pop_back();
          on_stack[w] = 0;
          order.push_back(w);
        } while (w != v);
        comp_first.push_back(order.size());
      }
      StateId done = v;
      call.pop_back();
      if (!call.empty()) low[call.back().first] = std::min(low[call.back().first], low[done]);
    }
  }
}

bool is_one(const Rational& x) {
  return mpz_cmp_ui(x.get_num_mpz_t(), 1) == 0 && mpz_cmp_ui(x.get_den_mpz_t(), 1) == 0;
}

}  // namespace

std::vector<Rational> evaluate_policy_exact(const StochasticGame& game, const ExactPolicy& policy,
                                            int max_block) {
  const int n = game.num_players();
  const StateId S = game.num_states();
  const Rational& beta = game.discount_exact();
  // The profile's Markov chain in compressed rows: expected reward per state, successor
  // states (non-terminal, each once, in order of first appearance) with their probabilities.
  // Weights of 1 (a pure profile and a certain move: nearly every state of a grid game)
  // skip the rational products.
  std::vector<Rational> reward(static_cast<std::size_t>(S) * n);
  Csr chain;
  chain.first.reserve(static_cast<std::size_t>(S) + 1);
  chain.first.push_back(0);
  std::vector<Rational> weight;
  std::vector<int> local(n);
  Rational pj, w, term;
  for (StateId s = 0; s < S; ++s) {
    if (!game.is_terminal(s)) {
      const std::size_t row = chain.next.size();
      const int J = game.num_joint_actions(s);
      for (int j = 0; j < J; ++j) {
        bool zero = false, one = true;
        for (int p = n, rest = j; p-- > 0;) {
          const int k = game.num_actions(s, p);
          local[p] = rest % k;
          rest /= k;
          const Rational& x = policy.strategy(s, p)[local[p]];
          zero = zero || sgn(x) == 0;
          one = one && is_one(x);
        }
        if (zero) continue;
        if (!one) {
          pj = 1;
          for (int p = 0; p < n; ++p) pj *= policy.strategy(s, p)[local[p]];
        }
        for (const Transition& t : game.transitions(s, j)) {
          const OutcomeKind& kind = game.outcome_kind(t.kind);
          const bool certain = one && is_one(kind.prob_exact);
          if (!certain) w = one ? kind.prob_exact : Rational(pj * kind.prob_exact);
          for (int p = 0; p < n; ++p) {
            Rational& r = reward[static_cast<std::size_t>(s) * n + p];
            if (certain) {
              r += kind.reward_exact[p];
            } else {
              term = w * kind.reward_exact[p];
              r += term;
            }
          }
          if (game.is_terminal(t.next)) continue;
          std::size_t i = row;
          while (i < chain.next.size() && chain.next[i] != t.next) ++i;
          if (i == chain.next.size()) {
            chain.next.push_back(t.next);
            if (weight.size() < chain.next.size())
              weight.resize(chain.next.size() + chain.next.size() / 2 + 16);
            weight[i] = 0;
          }
          if (certain)
            weight[i] += 1;
          else
            weight[i] += w;
        }
      }
    }
    chain.first.push_back(chain.next.size());
  }
  std::vector<StateId> order;
  std::vector<std::size_t> comp_first;
  components(chain, S, order, comp_first);
  std::vector<Rational> v(static_cast<std::size_t>(S) * n);
  std::vector<int> pos(S, -1);
  for (std::size_t c = 0; c + 1 < comp_first.size(); ++c) {
    const StateId* comp = order.data() + comp_first[c];
    const int m = static_cast<int>(comp_first[c + 1] - comp_first[c]);
    if (game.is_terminal(comp[0])) continue;
    if (m == 1 &&
        std::find(chain.of(comp[0]).begin(), chain.of(comp[0]).end(), comp[0]) == chain.of(comp[0]).end()) {
      // A state off every cycle: v(s) = r(s) + beta sum_t w(t) v(t) over solved successors.
      const StateId s = comp[0];
      for (int p = 0; p < n; ++p) {
        Rational& out = v[static_cast<std::size_t>(s) * n + p];
        out = 0;
        for (std::size_t e = chain.first[s]; e < chain.first[s + 1]; ++e) {
          const Rational& vt = v[static_cast<std::size_t>(chain.next[e]) * n + p];
          if (is_one(weight[e])) {
            out += vt;
          } else {
            term = weight[e] * vt;
            out += term;
          }
        }
        out *= beta;
        out += reward[static_cast<std::size_t>(s) * n + p];
      }
      continue;
    }
    if (m > max_block)
      throw ModelError("exact evaluation: a strongly connected block of " + std::to_string(m) +
                       " states exceeds the limit of " + std::to_string(max_block));
    for (int i = 0; i < m; ++i) pos[comp[i]] = i;
    std::vector<Rational> A(static_cast<std::size_t>(m) * m), B(static_cast<std::size_t>(m) * n);
    for (int i = 0; i < m; ++i) {
      StateId s = comp[i];
      A[static_cast<std::size_t>(i) * m + i] += 1;
      for (int p = 0; p < n; ++p)
        B[static_cast<std::size_t>(i) * n + p] = reward[static_cast<std::size_t>(s) * n + p];
      for (std::size_t e = chain.first[s]; e < chain.first[s + 1]; ++e) {
        const StateId t = chain.next[e];
        if (pos[t] >= 0) {
          A[static_cast<std::size_t>(i) * m + pos[t]] -= beta * weight[e];
        } else {  // already solved: a later block in topological order
          for (int p = 0; p < n; ++p)
            B[static_cast<std::size_t>(i) * n + p] +=
                beta * weight[e] * v[static_cast<std::size_t>(t) * n + p];
        }
      }
    }
    auto x = solve_exact(std::move(A), std::move(B), m, n);
    if (!x) throw ModelError("exact evaluation: singular system (discount must be below 1)");
    for (int i = 0; i < m; ++i)
      for (int p = 0; p < n; ++p)
        v[static_cast<std::size_t>(comp[i]) * n + p] = (*x)[static_cast<std::size_t>(i) * n + p];
    for (int i = 0; i < m; ++i) pos[comp[i]] = -1;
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
