#include "nashgrid/analysis/certificate.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <unordered_map>

#include "nashgrid/analysis/algebraic_values.h"
#include "nashgrid/analysis/exact_linear.h"
#include "nashgrid/analysis/parallel.h"
#include "nashgrid/analysis/policy_evaluation.h"
#include "nashgrid/core/distributed.h"
#include "nashgrid/core/error.h"

namespace nashgrid {

namespace {

template <class Values>
std::vector<Rational> deviation_gains_of(const StochasticGame& game, const ExactPolicy& policy,
                                         const Values& values, StateId s, int player) {
  const int n = game.num_players();
  auto q = state_q_exact(game, s, values);
  std::vector<Rational> by_action(game.num_actions(s, player));
  const int J = game.num_joint_actions(s);
  for (int j = 0; j < J; ++j) {
    int own = 0;
    const Rational w = policy.others_probability(game, s, j, player, own);
    if (sgn(w) != 0) by_action[own] += w * q[static_cast<std::size_t>(j) * n + player];
  }
  for (auto& x : by_action) x -= values[static_cast<std::size_t>(s) * n + player];
  return by_action;
}

}  // namespace

std::vector<Rational> deviation_gains(const StochasticGame& game, const ExactPolicy& policy,
                                      const std::vector<Rational>& values, StateId s, int player) {
  return deviation_gains_of(game, policy, values, s, player);
}

std::vector<Rational> deviation_gains(const StochasticGame& game, const ExactPolicy& policy,
                                      const ExactValues& values, StateId s, int player) {
  return deviation_gains_of(game, policy, values, s, player);
}

namespace {

bool is_one(const Rational& x) {
  return mpz_cmp_ui(x.get_num_mpz_t(), 1) == 0 && mpz_cmp_ui(x.get_den_mpz_t(), 1) == 0;
}

// The worst one-shot gain found in a run of states: the first (state, player, action) in
// order attaining the maximum, as one loop over all states would find it.
struct WorstGain {
  bool any = false;
  Rational gain;
  StateId state = -1;
  int player = -1, action = -1;
  void offer(const Rational& g, StateId s, int p, int a) {
    if (!any || g > gain) {
      any = true;
      gain = g;
      state = s;
      player = p;
      action = a;
    }
  }
  // For the other ranks under mpirun: "state player action gain", or "" for none.
  std::string text() const {
    return any ? std::to_string(state) + " " + std::to_string(player) + " " + std::to_string(action) + " " +
                     gain.get_str(62)
               : std::string();
  }
  static WorstGain parse(const std::string& t) {
    WorstGain w;
    if (t.empty()) return w;
    const auto a = t.find(' '), b = t.find(' ', a + 1), c = t.find(' ', b + 1);
    w.any = true;
    w.state = static_cast<StateId>(std::stoll(t.substr(0, a)));
    w.player = std::stoi(t.substr(a + 1, b - a - 1));
    w.action = std::stoi(t.substr(b + 1, c - b - 1));
    w.gain.set_str(t.substr(c + 1), 62);
    return w;
  }
};

// Every player's one-shot deviation gains in s, exactly as deviation_gains computes them,
// but with the exact Q of a joint action formed only for the players whose deviations weigh
// it (for a pure profile 7 of 16 joint actions in an open room), once for all players, in
// rationals that keep their storage from state to state.
struct GainWorkspace {
  std::vector<std::vector<Rational>> by_action;
  std::vector<Rational> weight, q;
  std::vector<int> local, num_actions;
  std::vector<char> needed, weight_one;
  Rational term;

  void state_gains(const StochasticGame& game, const ExactPolicy& policy, const ExactValues& values,
                   StateId s) {
    const int n = game.num_players();
    by_action.resize(n);
    weight.resize(n);
    q.resize(n);
    local.resize(n);
    num_actions.resize(n);
    needed.resize(n);
    weight_one.resize(n);
    for (int p = 0; p < n; ++p) {
      num_actions[p] = game.num_actions(s, p);
      by_action[p].resize(num_actions[p]);
      for (auto& x : by_action[p]) x = 0;
    }
    const int J = game.num_joint_actions(s);
    for (int j = 0; j < J; ++j) {
      for (int p = n, rest = j; p-- > 0;) {
        local[p] = rest % num_actions[p];
        rest /= num_actions[p];
      }
      // Player p's deviation weighs j by the others' probabilities of their parts of j.
      int zero_players = 0, zero_at = -1;
      for (int p = 0; p < n; ++p)
        if (sgn(policy.strategy(s, p)[local[p]]) == 0) ++zero_players, zero_at = p;
      if (zero_players > 1) continue;
      bool any = false;
      for (int p = 0; p < n; ++p) {
        needed[p] = zero_players == 0 || zero_at == p;
        if (!needed[p]) continue;
        weight_one[p] = 1;
        for (int o = 0; o < n; ++o)
          if (o != p && !is_one(policy.strategy(s, o)[local[o]])) weight_one[p] = 0;
        if (!weight_one[p]) {
          weight[p] = 1;
          for (int o = 0; o < n; ++o)
            if (o != p) weight[p] *= policy.strategy(s, o)[local[o]];
        }
        any = true;
      }
      if (!any) continue;
      for (int p = 0; p < n; ++p)
        if (needed[p]) q[p] = 0;
      for (const Transition& t : game.transitions(s, j)) {
        const OutcomeKind& k = game.outcome_kind(t.kind);
        const bool certain = is_one(k.prob_exact);
        for (int p = 0; p < n; ++p) {
          if (!needed[p]) continue;
          term = game.discount_exact() * values[static_cast<std::size_t>(t.next) * n + p];
          term += k.reward_exact[p];
          if (!certain) term *= k.prob_exact;
          q[p] += term;
        }
      }
      for (int p = 0; p < n; ++p)
        if (needed[p]) {
          if (weight_one[p]) {
            by_action[p][local[p]] += q[p];
          } else {
            term = weight[p] * q[p];
            by_action[p][local[p]] += term;
          }
        }
    }
    for (int p = 0; p < n; ++p)
      for (auto& x : by_action[p]) x -= values[static_cast<std::size_t>(s) * n + p];
  }
};

// The one-shot deviation gains of a state where every player is pure: player p's deviation
// to a weighs the one joint action with the others' played actions, whose Q is, for a certain
// outcome (kind k, next t), r_k^p + beta v^p(t): computed once per distinct (kind, player,
// v(t)) and compared once per distinct (that Q, v^p(s)), so a grid game's million states cost
// lookups, not rational arithmetic. Gains are formed exactly only where they can be the
// worst one so far.
struct PureGains {
  std::unordered_map<std::uint64_t, std::uint32_t> q_index;  // BackupMemo::key -> into q
  std::vector<Rational> q;
  std::unordered_map<std::uint64_t, int> sign;  // (q index, id of v^p(s)) -> sgn(Q - v^p(s))
  std::vector<int> local;
  Rational general_q, term, gain;

  template <class Offer>
  void state_gains(const StochasticGame& game, const ExactValues& values, StateId s, int pure_joint,
                   char& state_ok, Offer&& offer, bool& best_nonnegative) {
    const int n = game.num_players();
    local.resize(n);
    for (int p = n, rest = pure_joint; p-- > 0;) {
      local[p] = rest % game.num_actions(s, p);
      rest /= game.num_actions(s, p);
    }
    for (int p = 0; p < n; ++p) {
      const std::size_t at = static_cast<std::size_t>(s) * n + p;
      const ExactValues::Id own_value = values.id(at);
      const int played = local[p];
      for (int a = 0; a < game.num_actions(s, p); ++a) {
        local[p] = a;
        int joint = 0;
        for (int o = 0; o < n; ++o) joint = joint * game.num_actions(s, o) + local[o];
        const auto ts = game.transitions(s, joint);
        const Rational* qa = nullptr;
        int sg = 0;
        if (ts.size() == 1 && is_one(game.outcome_kind(ts[0].kind).prob_exact)) {
          const ExactValues::Id next =
              game.is_terminal(ts[0].next) ? 0 : values.id(static_cast<std::size_t>(ts[0].next) * n + p);
          const std::uint64_t key = BackupMemo::key(ts[0].kind, p, next, n);
          auto it = q_index.find(key);
          if (it == q_index.end()) {
            term = game.discount_exact() * values.value(next);
            term += game.outcome_kind(ts[0].kind).reward_exact[p];
            it = q_index.emplace(key, static_cast<std::uint32_t>(q.size())).first;
            q.push_back(term);
          }
          qa = &q[it->second];
          const std::uint64_t pair = static_cast<std::uint64_t>(it->second) << 32 | own_value;
          auto sit = sign.find(pair);
          if (sit == sign.end()) sit = sign.emplace(pair, cmp(*qa, values.value(own_value))).first;
          sg = sit->second;
        } else {
          general_q = 0;
          for (const Transition& t : ts) {
            const OutcomeKind& k = game.outcome_kind(t.kind);
            term = game.discount_exact() * values[static_cast<std::size_t>(t.next) * n + p];
            term += k.reward_exact[p];
            if (!is_one(k.prob_exact)) term *= k.prob_exact;
            general_q += term;
          }
          qa = &general_q;
          sg = cmp(general_q, values.value(own_value));
        }
        if (sg > 0) state_ok = 0;
        // A gain <= 0 cannot be a new worst once the worst so far is >= 0 (ties keep the first).
        if (sg <= 0 && best_nonnegative) continue;
        gain = *qa - values.value(own_value);
        offer(gain, s, p, a);
      }
      local[p] = played;
    }
  }
};

}  // namespace

Certificate certify_exact(const StochasticGame& game, const ExactPolicy& policy, int threads) {
  return certify_exact(game, ExactPolicy(policy), threads);
}

Certificate certify_exact(const StochasticGame& game, ExactPolicy&& policy_in, int threads) {
  Certificate c(std::move(policy_in));
  const ExactPolicy& policy = c.policy;
  c.values = evaluate_policy_exact(game, policy);
  c.state_ok.assign(game.num_states(), 1);
  // Under mpirun each rank checks a block of states [first, S); the verdicts are gathered below.
  Communicator& ranks = current_communicator();
  const auto block = block_of(static_cast<std::size_t>(game.num_states()), ranks.rank(), ranks.size());
  const std::size_t first = block.first, S = block.second;
  constexpr std::size_t kChunk = 2048;
  const std::size_t chunks = (S - first + kChunk - 1) / kChunk;
  std::vector<WorstGain> worst(chunks);
  ThreadPool pool(S - first >= 4 * kChunk ? (threads > 0 ? threads : default_thread_count()) : 1);
  std::vector<GainWorkspace> ws(pool.size());
  std::vector<PureGains> pure_ws(pool.size());
  // One chunk of states per task, so the task index names the chunk whoever runs it.
  pool.run(chunks, 1, [&](std::size_t lo, std::size_t hi, int w) {
    for (std::size_t chunk = lo; chunk < hi; ++chunk) {
      WorstGain& best = worst[chunk];
      auto offer = [&](const Rational& g, StateId s, int p, int a) { best.offer(g, s, p, a); };
      for (std::size_t i = first + chunk * kChunk; i < std::min(S, first + (chunk + 1) * kChunk); ++i) {
        const auto s = static_cast<StateId>(i);
        if (game.is_terminal(s)) continue;
        if (const int pure = pure_joint_action(game, policy, s); pure >= 0) {
          bool best_nonnegative = best.any && sgn(best.gain) >= 0;
          pure_ws[w].state_gains(
              game, c.values, s, pure, c.state_ok[s],
              [&](const Rational& g, StateId st, int p, int a) {
                offer(g, st, p, a);
                best_nonnegative = sgn(best.gain) >= 0;
              },
              best_nonnegative);
          continue;
        }
        ws[w].state_gains(game, policy, c.values, s);
        for (int p = 0; p < game.num_players(); ++p) {
          const auto& gains = ws[w].by_action[p];
          for (int a = 0; a < static_cast<int>(gains.size()); ++a) {
            if (sgn(gains[a]) > 0) c.state_ok[s] = 0;
            best.offer(gains[a], s, p, a);
          }
        }
      }
    }
  });
  WorstGain all;
  for (const auto& wg : worst)
    if (wg.any) all.offer(wg.gain, wg.state, wg.player, wg.action);
  if (ranks.size() > 1) {  // every rank's verdicts and worst gain, in state order
    share_blocks(ranks, c.state_ok);
    const auto mine = all.text();
    all = WorstGain();
    for (const std::string& t : ranks.allgather_strings(mine))
      if (const WorstGain wg = WorstGain::parse(t); wg.any)
        all.offer(wg.gain, wg.state, wg.player, wg.action);
  }
  if (all.any) {
    c.max_gain = all.gain;
    c.worst_state = all.state;
    c.worst_player = all.player;
    c.worst_action = all.action;
  }
  c.epsilon = sgn(c.max_gain) > 0 ? Rational(c.max_gain / (1 - game.discount_exact())) : Rational(0);
  c.status = sgn(c.max_gain) <= 0 ? Certificate::Status::kExact : Certificate::Status::kViolated;
  return c;
}

namespace {

// With the supports of a two-player stage game fixed, the opponent's mixture must make a
// player indifferent over its own support: sum_j A[i][j] y_j = c (i in S1), sum_j y_j = 1.
// Solvable exactly when |S1| = |S2| and the system is regular; returns false otherwise.
bool solve_indifference(const std::vector<Rational>& q, int n_rows, int n_cols, int payoff_player,
                        const std::vector<int>& own_support, const std::vector<int>& other_support,
                        std::vector<Rational>& other_strategy, int other_count) {
  const int m = static_cast<int>(other_support.size());
  if (static_cast<int>(own_support.size()) != m) return false;
  // Unknowns: y over other_support, then c. Equations: m indifference rows, one sum row.
  const int u = m + 1;
  std::vector<Rational> A(static_cast<std::size_t>(u) * u), B(u);
  for (int r = 0; r < m; ++r) {
    for (int c = 0; c < m; ++c) {
      int row = payoff_player == 0 ? own_support[r] : other_support[c];
      int col = payoff_player == 0 ? other_support[c] : own_support[r];
      A[static_cast<std::size_t>(r) * u + c] =
          q[(static_cast<std::size_t>(row) * n_cols + col) * 2 + payoff_player];
    }
    A[static_cast<std::size_t>(r) * u + m] = -1;
  }
  for (int c = 0; c < m; ++c) A[static_cast<std::size_t>(m) * u + c] = 1;
  B[m] = 1;
  auto x = solve_exact(std::move(A), std::move(B), u, 1);
  if (!x) return false;
  for (int c = 0; c < m; ++c)
    if (sgn((*x)[c]) < 0) return false;
  other_strategy.assign(other_count, Rational(0));
  for (int c = 0; c < m; ++c) other_strategy[other_support[c]] = (*x)[c];
  (void)n_rows;
  return true;
}

// One exact refinement round: at every state where someone mixes, re-solve the indifference
// conditions against Q computed from the current exact values. Returns whether anything moved.
bool refine(const StochasticGame& game, ExactPolicy& policy, const std::vector<Rational>& values) {
  bool moved = false;
  for (StateId s = 0; s < game.num_states(); ++s) {
    if (game.is_terminal(s)) continue;
    std::vector<int> sup[2];
    bool mixed = false;
    for (int p = 0; p < 2; ++p) {
      auto st = policy.strategy(s, p);
      for (int a = 0; a < static_cast<int>(st.size()); ++a)
        if (sgn(st[a]) > 0) sup[p].push_back(a);
      mixed |= sup[p].size() > 1;
    }
    if (!mixed) continue;
    auto q = state_q_exact(game, s, values);
    const int R = game.num_actions(s, 0), C = game.num_actions(s, 1);
    std::vector<Rational> x, y;
    // Player 1 indifferent over sup[0] fixes y; player 2 indifferent over sup[1] fixes x.
    if (!solve_indifference(q, R, C, 0, sup[0], sup[1], y, C)) continue;
    if (!solve_indifference(q, R, C, 1, sup[1], sup[0], x, R)) continue;
    auto s0 = policy.strategy(s, 0), s1 = policy.strategy(s, 1);
    for (int a = 0; a < R; ++a)
      if (s0[a] != x[a]) s0[a] = x[a], moved = true;
    for (int a = 0; a < C; ++a)
      if (s1[a] != y[a]) s1[a] = y[a], moved = true;
  }
  return moved;
}

double payoff_scale(const StochasticGame& game) {
  double scale = 1;
  for (std::size_t k = 0; k < game.num_outcome_kinds(); ++k)
    for (double r : game.outcome_kind(static_cast<std::uint32_t>(k)).reward)
      scale = std::max(scale, std::abs(r));
  return scale / (1 - game.discount());
}

// The stages of certify(), in the order it runs them. Each takes the certificate of the
// stage before (or the double fixed point, for the first) and returns the best one so far.

// 1-3. The double profile as exact rationals (rationalize), its exact values (the linear
// system of the profile's chain) and every one-shot deviation gain (certify_exact). A game too
// large to evaluate exactly gets the double evaluation, marked unchecked.
Certificate certify_rational_profile(const StochasticGame& game, const StationaryPolicy& policy,
                                     double tolerance, int threads) {
  try {
    return certify_exact(game, rationalize(game, policy, tolerance), threads);
  } catch (const ModelError& e) {
    Certificate c(rationalize(game, policy, tolerance));
    c.status = Certificate::Status::kUnchecked;
    c.unchecked_reason = e.what();
    std::vector<Rational> values;
    for (double v : evaluate_policy(game, policy)) values.push_back(rational_from_double(v));
    c.values = ExactValues(values);
    c.state_ok.assign(game.num_states(), 0);
    return c;
  }
}

// 4. Two players: rounds of exact refinement of the states where someone mixes; each is a
// step of the fixed-support fixed-point map, which ends at once when the fixed point is
// rational with small denominators. The rounds are few because the denominators of an
// irrational fixed point grow with each one. Returns the first exact certificate, or the one
// of smallest gain.
Certificate refine_mixed_states(const StochasticGame& game, const StationaryPolicy& policy, Certificate best,
                                int threads) {
  ExactPolicy exact = best.policy;  // refined apart from the best certificate so far
  std::vector<Rational> values = best.values.to_vector();
  for (int round = 0; round < 4; ++round) {
    if (!refine(game, exact, values)) break;
    // Refinement repairs rounding, not a wrong profile: it may not move far from the input.
    double moved = 0;
    for (StateId s = 0; s < game.num_states(); ++s) {
      auto a = exact.state_strategies(s);
      auto b = policy.state_strategies(s);
      for (std::size_t k = 0; k < a.size(); ++k) moved = std::max(moved, std::abs(a[k].get_d() - b[k]));
    }
    if (moved > 1e-6) break;
    Certificate c = certify_exact(game, exact, threads);
    if (c.status == Certificate::Status::kExact) return c;
    values = c.values.to_vector();
    if (c.max_gain < best.max_gain) best = std::move(c);
  }
  return best;
}

// 5. A profile within the tolerance is approximate. With the supports fixed the values
// solve polynomial equations; where they can be solved in closed form, either the exact
// rational equilibrium follows (returned, certified exactly) or the values are proven
// irrational (said in the certificate).
Certificate solve_values_in_closed_form(const StochasticGame& game, Certificate best, int threads) {
  best.status = Certificate::Status::kApproximate;
  auto forms = algebraic_values(game, best);
  bool all_rational = !forms.empty();
  for (const auto& f : forms) {
    best.value_forms.push_back(f.describe());
    best.proven_irrational = best.proven_irrational || f.proven_irrational;
    all_rational = all_rational && f.rational;
  }
  if (all_rational) {
    std::vector<Rational> values = best.values.to_vector();
    for (const auto& f : forms) values[static_cast<std::size_t>(f.state) * 2 + f.player] = f.exact;
    ExactPolicy candidate = best.policy;
    refine(game, candidate, values);
    Certificate c = certify_exact(game, candidate, threads);
    if (c.status == Certificate::Status::kExact) return c;
  }
  return best;
}

}  // namespace

Certificate certify(const StochasticGame& game, const StationaryPolicy& policy, double tolerance,
                    int threads) {
  Certificate c = certify_rational_profile(game, policy, tolerance, threads);
  if (c.status == Certificate::Status::kUnchecked || c.status == Certificate::Status::kExact) return c;
  if (game.num_players() == 2) c = refine_mixed_states(game, policy, std::move(c), threads);
  if (c.status == Certificate::Status::kExact) return c;
  if (c.max_gain.get_d() > tolerance * payoff_scale(game)) return c;  // violated: stays so
  return solve_values_in_closed_form(game, std::move(c), threads);
}

std::size_t certificate_memory(const StochasticGame& game) {
  const auto S = static_cast<std::size_t>(game.num_states());
  const auto n = static_cast<std::size_t>(game.num_players());
  std::size_t actions = 0, lottery_states = 0;
  for (StateId s = 0; s < game.num_states(); ++s) {
    for (int p = 0; p < game.num_players(); ++p) actions += static_cast<std::size_t>(game.num_actions(s, p));
    for (int j = 0; j < game.num_joint_actions(s); ++j)
      if (game.transitions(s, j).size() > 1) {
        ++lottery_states;
        break;
      }
  }
  // Two certificates are alive at a time (the best so far and the candidate), each an exact
  // profile (4 bytes an entry, 8 per state and player) and values (4 bytes per state and
  // player; the tables of distinct rationals are small). The evaluation's chain, strongly
  // connected components and their work lists take ~80 bytes a state while it runs; a state
  // with a lottery keeps its expected rewards and weights as rationals (~100 bytes each).
  return 2 * (actions * 4 + S * n * 12) + S * 80 + lottery_states * (n + 8) * 100;
}

std::string decimal_upper_bound(const Rational& x) {
  if (sgn(x) <= 0) return "0";
  // The exponent e with 10^e <= x < 10^(e+1), from the double, then made exact.
  int e = static_cast<int>(std::floor(std::log10(x.get_d())));
  auto pow10 = [](int k) {
    mpz_class p;
    mpz_ui_pow_ui(p.get_mpz_t(), 10, static_cast<unsigned long>(std::abs(k)));
    return k >= 0 ? Rational(p) : Rational(mpz_class(1), p);
  };
  while (pow10(e) > x) --e;
  while (pow10(e + 1) <= x) ++e;
  const Rational unit = pow10(e - 1);  // two significant digits
  const Rational ratio = x / unit;
  mpz_class m;
  mpz_cdiv_q(m.get_mpz_t(), ratio.get_num_mpz_t(), ratio.get_den_mpz_t());
  if (m == 100) {
    m = 10;
    ++e;
  }
  const std::string digits = m.get_str();
  return digits.substr(0, 1) + "." + digits.substr(1) + "e" + std::to_string(e);
}

std::string Certificate::worst_deviation(const StochasticGame& game) const {
  if (worst_state < 0) return "no state";
  char gain[64];
  std::snprintf(gain, sizeof gain, "%.3g", max_gain.get_d());
  return game.player_names()[worst_player] + " gains " + gain + " by playing " +
         game.action_names()[game.legal_actions(worst_state, worst_player)[worst_action]] +
         " once in state " + game.state_label(worst_state);
}

const char* Certificate::status_name(Status s) {
  switch (s) {
    case Status::kExact:
      return "exact";
    case Status::kApproximate:
      return "approximate";
    case Status::kUnchecked:
      return "unchecked";
    case Status::kViolated:
      break;
  }
  return "violated";
}

std::string Certificate::summary(const StochasticGame& game) const {
  switch (status) {
    case Status::kExact:
      return "certified: an exact stationary Nash equilibrium (no one-shot deviation gains, checked in "
             "rational arithmetic)";
    case Status::kApproximate: {
      std::string forms;
      for (const auto& f : value_forms) forms += (forms.empty() ? "" : "; ") + f;
      std::string head =
          proven_irrational
              ? "certified approximately: the exact values are irrational (" + forms + ")"
              : "certified approximately: no rational fixed point with these supports was found" +
                    (forms.empty() ? std::string(" (the exact values may be irrational)")
                                   : " (" + forms + ")");
      char eps[64];
      std::snprintf(eps, sizeof eps, "%.3g", epsilon.get_d());
      return head +
             "; a rational approximation of the profile is an exact epsilon-equilibrium, epsilon = " + eps +
             " (checked in rational arithmetic); the largest one-shot gain: " + worst_deviation(game) +
             "; so no deviation gains more than " + decimal_upper_bound(epsilon) +
             " (an exact bound on max gain / (1 - discount))";
    }
    case Status::kUnchecked:
      return "not certified: " + unchecked_reason;
    case Status::kViolated:
      break;
  }
  std::string who =
      worst_state >= 0
          ? game.player_names()[worst_player] + " gains " + std::to_string(max_gain.get_d()) +
                " by playing " +
                game.action_names()[game.legal_actions(worst_state, worst_player)[worst_action]] +
                " once in state " + game.state_label(worst_state)
          : std::string("no state");
  return "not an equilibrium: " + who;
}

}  // namespace nashgrid
