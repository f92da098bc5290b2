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

// The played joint action of s when every player's strategy there is pure (each an entry
// 1, the others 0); -1 otherwise.
int pure_joint_action(const StochasticGame& game, const ExactPolicy& policy, StateId s) {
  int joint = 0;
  for (int p = 0; p < game.num_players(); ++p) {
    const auto st = policy.strategy(s, p);
    int played = -1;
    for (int a = 0; a < static_cast<int>(st.size()); ++a) {
      if (sgn(st[a]) == 0) continue;
      if (played >= 0 || !is_one(st[a])) return -1;
      played = a;
    }
    if (played < 0) return -1;
    joint = joint * static_cast<int>(st.size()) + played;
  }
  return joint;
}

std::uint64_t BackupMemo::key(std::uint32_t kind, int player, ExactValues::Id next_value, int n) {
  return (static_cast<std::uint64_t>(kind) * static_cast<std::uint64_t>(n) +
          static_cast<std::uint64_t>(player))
             << 32 |
         next_value;
}

ExactValues evaluate_policy_exact(const StochasticGame& game, const ExactPolicy& policy, int max_block) {
  const int n = game.num_players();
  const StateId S = game.num_states();
  const Rational& beta = game.discount_exact();
  // The profile's Markov chain in compressed rows: successor states (non-terminal, each once,
  // in order of first appearance). Nearly every state of a grid game is "simple": every
  // player pure and the played joint action one certain outcome (kind k, next state t), so
  // v(s) = r_k + beta v(t) without any weights or rewards stored. The others keep their
  // expected rewards and edge weights exactly, in side tables (general_[s] -> their rows).
  Csr chain;
  chain.first.reserve(static_cast<std::size_t>(S) + 1);
  chain.first.push_back(0);
  chain.next.reserve(static_cast<std::size_t>(S));
  std::vector<std::uint32_t> simple_kind(S, UINT32_MAX);  // the certain outcome's kind, or none
  std::vector<StateId> simple_next(S, -1);
  std::vector<std::int32_t> general(S, -1);  // -> into general_reward (n each), general_weight_first
  std::vector<Rational> general_reward, general_weight;
  std::vector<std::size_t> general_weight_first;  // [g] -> into general_weight (one per edge)
  std::vector<Rational> weight;                   // scratch, per edge of the current row
  std::vector<Rational> reward(n);
  std::vector<int> local(n);
  Rational pj, w, term;
  for (StateId s = 0; s < S; ++s) {
    if (game.is_terminal(s)) {
      chain.first.push_back(chain.next.size());
      continue;
    }
    const int pure = pure_joint_action(game, policy, s);
    if (pure >= 0) {
      const auto ts = game.transitions(s, pure);
      if (ts.size() == 1 && is_one(game.outcome_kind(ts[0].kind).prob_exact)) {
        simple_kind[s] = ts[0].kind;
        simple_next[s] = ts[0].next;
        if (!game.is_terminal(ts[0].next)) chain.next.push_back(ts[0].next);
        chain.first.push_back(chain.next.size());
        continue;
      }
    }
    // Weights of 1 (a pure profile and a certain move) skip the rational products.
    const std::size_t row = chain.next.size();
    for (auto& r : reward) r = 0;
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
          if (certain) {
            reward[p] += kind.reward_exact[p];
          } else {
            term = w * kind.reward_exact[p];
            reward[p] += term;
          }
        }
        if (game.is_terminal(t.next)) continue;
        std::size_t i = row;
        while (i < chain.next.size() && chain.next[i] != t.next) ++i;
        if (i == chain.next.size()) {
          chain.next.push_back(t.next);
          if (weight.size() < i - row + 1) weight.resize(i - row + 1 + 16);
          weight[i - row] = 0;
        }
        if (certain)
          weight[i - row] += 1;
        else
          weight[i - row] += w;
      }
    }
    general[s] = static_cast<std::int32_t>(general_weight_first.size());
    general_weight_first.push_back(general_weight.size());
    for (std::size_t i = row; i < chain.next.size(); ++i) general_weight.push_back(weight[i - row]);
    for (int p = 0; p < n; ++p) general_reward.push_back(reward[p]);
    chain.first.push_back(chain.next.size());
  }
  static const Rational kOne(1);
  auto edge_weight = [&](StateId s, std::size_t e) -> const Rational& {
    return general[s] < 0 ? kOne : general_weight[general_weight_first[general[s]] + (e - chain.first[s])];
  };
  auto state_reward = [&](StateId s, int p) -> const Rational& {
    return general[s] < 0 ? game.outcome_kind(simple_kind[s]).reward_exact[p]
                          : general_reward[static_cast<std::size_t>(general[s]) * n + p];
  };
  std::vector<StateId> order;
  std::vector<std::size_t> comp_first;
  components(chain, S, order, comp_first);
  ExactValues v(static_cast<std::size_t>(S) * n);
  BackupMemo memo;
  Rational out;
  std::vector<int> pos(S, -1);
  for (std::size_t c = 0; c + 1 < comp_first.size(); ++c) {
    const StateId* comp = order.data() + comp_first[c];
    const int m = static_cast<int>(comp_first[c + 1] - comp_first[c]);
    if (game.is_terminal(comp[0])) continue;
    if (m == 1 &&
        std::find(chain.of(comp[0]).begin(), chain.of(comp[0]).end(), comp[0]) == chain.of(comp[0]).end()) {
      // A state off every cycle: v(s) = r(s) + beta sum_t w(t) v(t) over solved successors.
      const StateId s = comp[0];
      if (general[s] < 0) {  // r_k + beta v(t), once per distinct (kind, player, v(t))
        const StateId t = simple_next[s];
        for (int p = 0; p < n; ++p) {
          const ExactValues::Id next = game.is_terminal(t) ? 0 : v.id(static_cast<std::size_t>(t) * n + p);
          v.set(static_cast<std::size_t>(s) * n + p, memo.backup(game, v, simple_kind[s], p, next));
        }
        continue;
      }
      for (int p = 0; p < n; ++p) {
        out = 0;
        for (std::size_t e = chain.first[s]; e < chain.first[s + 1]; ++e) {
          const Rational& vt = v[static_cast<std::size_t>(chain.next[e]) * n + p];
          const Rational& we = edge_weight(s, e);
          if (is_one(we)) {
            out += vt;
          } else {
            term = we * vt;
            out += term;
          }
        }
        out *= beta;
        out += state_reward(s, p);
        v.set(static_cast<std::size_t>(s) * n + p, out);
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
      for (int p = 0; p < n; ++p) B[static_cast<std::size_t>(i) * n + p] = state_reward(s, p);
      for (std::size_t e = chain.first[s]; e < chain.first[s + 1]; ++e) {
        const StateId t = chain.next[e];
        if (pos[t] >= 0) {
          A[static_cast<std::size_t>(i) * m + pos[t]] -= beta * edge_weight(s, e);
        } else {  // already solved: a later block in topological order
          for (int p = 0; p < n; ++p)
            B[static_cast<std::size_t>(i) * n + p] +=
                beta * edge_weight(s, e) * v[static_cast<std::size_t>(t) * n + p];
        }
      }
    }
    auto x = solve_exact(std::move(A), std::move(B), m, n);
    if (!x) throw ModelError("exact evaluation: singular system (discount must be below 1)");
    for (int i = 0; i < m; ++i)
      for (int p = 0; p < n; ++p)
        v.set(static_cast<std::size_t>(comp[i]) * n + p, (*x)[static_cast<std::size_t>(i) * n + p]);
    for (int i = 0; i < m; ++i) pos[comp[i]] = -1;
  }
  return v;
}

ExactValues::Id BackupMemo::backup(const StochasticGame& game, ExactValues& values, std::uint32_t kind,
                                   int player, ExactValues::Id next_value) {
  const std::uint64_t k = key(kind, player, next_value, game.num_players());
  if (auto it = ids_.find(k); it != ids_.end()) return it->second;
  x_ = game.discount_exact() * values.value(next_value);
  x_ += game.outcome_kind(kind).reward_exact[player];
  const ExactValues::Id id = values.intern(x_);
  ids_.emplace(k, id);
  return id;
}

namespace {

template <class Values>
std::vector<Rational> state_q_exact_of(const StochasticGame& game, StateId s, const Values& values) {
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

}  // namespace

std::vector<Rational> state_q_exact(const StochasticGame& game, StateId s,
                                    const std::vector<Rational>& values) {
  return state_q_exact_of(game, s, values);
}

std::vector<Rational> state_q_exact(const StochasticGame& game, StateId s, const ExactValues& values) {
  return state_q_exact_of(game, s, values);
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
