#include "nashgrid/analysis/stage_table.h"

#include <algorithm>
#include <cmath>
#include <set>

#include "nashgrid/analysis/exact_linear.h"
#include "nashgrid/analysis/policy_evaluation.h"
#include "nashgrid/equilibrium/bimatrix.h"
#include "nashgrid/equilibrium/pure.h"
#include "nashgrid/equilibrium/vertex_enumeration.h"

namespace nashgrid {

namespace {

std::vector<std::vector<Rational>> strategies_at(const StochasticGame& game, const ExactPolicy& policy,
                                                 StateId s) {
  std::vector<std::vector<Rational>> out;
  for (int p = 0; p < game.num_players(); ++p) {
    auto st = policy.strategy(s, p);
    out.emplace_back(st.begin(), st.end());
  }
  return out;
}

std::vector<Rational> stage_values(const std::vector<Rational>& q, int n, int cols,
                                   const std::vector<std::vector<Rational>>& st) {
  std::vector<Rational> v(n);
  const int rows = static_cast<int>(st[0].size());
  for (int i = 0; i < rows; ++i)
    for (int j = 0; j < cols; ++j) {
      Rational w = st[0][i] * st[1][j];
      if (sgn(w) == 0) continue;
      for (int p = 0; p < n; ++p) v[p] += w * q[(static_cast<std::size_t>(i) * cols + j) * n + p];
    }
  return v;
}

}  // namespace

StageTable stage_table(const StochasticGame& game, const Certificate& certificate, StateId s) {
  StageTable t;
  t.state = s;
  const int n = game.num_players();
  for (int p = 0; p < n; ++p) {
    t.action_names.emplace_back();
    for (auto a : game.legal_actions(s, p)) t.action_names.back().push_back(game.action_names()[a]);
    t.values.push_back(certificate.values[static_cast<std::size_t>(s) * n + p]);
  }
  t.certified = !certificate.state_ok.empty() && certificate.state_ok[s] != 0;
  if (game.is_terminal(s)) return t;
  t.q = state_q_exact(game, s, certificate.values);
  auto own = strategies_at(game, certificate.policy, s);
  if (n == 2) {
    const int R = game.num_actions(s, 0), C = game.num_actions(s, 1);
    Bimatrix<Rational> bm(R, C);
    for (int i = 0; i < R; ++i)
      for (int j = 0; j < C; ++j) {
        bm.A(i, j) = t.q[(static_cast<std::size_t>(i) * C + j) * 2];
        bm.B(i, j) = t.q[(static_cast<std::size_t>(i) * C + j) * 2 + 1];
      }
    t.equilibria = extreme_equilibria(bm);
  } else {
    // n players: the pure stage equilibria, exactly (the mixed ones have no finite exact list).
    std::vector<int> na;
    for (int p = 0; p < n; ++p) na.push_back(game.num_actions(s, p));
    NormalFormGame<Rational> nf(na);
    std::copy(t.q.begin(), t.q.end(), nf.payoffs().begin());
    t.equilibria = pure_equilibria(nf);
  }
  for (std::size_t k = 0; k < t.equilibria.size(); ++k)
    if (t.equilibria[k].strategies == own) t.chosen = static_cast<int>(k);
  if (t.chosen < 0) {
    Equilibrium<Rational> e;
    e.strategies = own;
    e.payoffs = n == 2 ? stage_values(t.q, n, game.num_actions(s, 1), own) : t.values;
    t.equilibria.push_back(std::move(e));
    t.chosen = static_cast<int>(t.equilibria.size()) - 1;
  }
  return t;
}

std::vector<PathStep> equilibrium_path(const StochasticGame& game, const ExactPolicy& policy, StateId s,
                                       int max_steps) {
  std::vector<PathStep> path;
  std::set<StateId> seen;
  for (int step = 0; step <= max_steps; ++step) {
    PathStep ps;
    ps.state = s;
    ps.strategies = strategies_at(game, policy, s);
    if (game.is_terminal(s) || seen.count(s) || step == max_steps) {
      path.push_back(std::move(ps));
      break;
    }
    seen.insert(s);
    // The most probable joint action; ties go to the lowest index.
    const int J = game.num_joint_actions(s);
    Rational best = -1;
    for (int j = 0; j < J; ++j) {
      Rational pj = policy.joint_probability(game, s, j);
      if (pj > best) best = pj, ps.joint = j;
    }
    Rational best_out = -1;
    StateId next = s;
    for (const Transition& tr : game.transitions(s, ps.joint)) {
      const Rational& pr = game.outcome_kind(tr.kind).prob_exact;
      if (pr > best_out) best_out = pr, next = tr.next;
    }
    ps.probability = best * best_out;
    path.push_back(std::move(ps));
    s = next;
  }
  return path;
}

std::vector<LocalEquilibrium> self_consistent_stage_equilibria(const StochasticGame& game,
                                                               const Certificate& base, StateId s) {
  std::vector<LocalEquilibrium> out;
  if (game.num_players() != 2 || game.is_terminal(s)) return out;
  const int R = game.num_actions(s, 0), C = game.num_actions(s, 1);
  StageTable table = stage_table(game, base, s);
  std::set<std::string> seen_supports;
  for (const auto& eq : table.equilibria) {
    std::vector<int> sup[2];
    for (int p = 0; p < 2; ++p)
      for (int a = 0; a < static_cast<int>(eq.strategies[p].size()); ++a)
        if (sgn(eq.strategies[p][a]) > 0) sup[p].push_back(a);
    if (sup[0].size() != sup[1].size()) continue;  // a degenerate equilibrium: no unique fixed point
    std::string key;
    for (int p = 0; p < 2; ++p) {
      for (int a : sup[p]) key += std::to_string(a) + ",";
      key += "|";
    }
    if (!seen_supports.insert(key).second) continue;
    // Fixed-point iteration on v(s) (a beta-contraction), in doubles converted exactly to
    // rationals for the small indifference solves.
    std::vector<double> values(base.values.size());
    for (std::size_t k = 0; k < values.size(); ++k) values[k] = base.values[k].get_d();
    std::vector<double> x(R), y(C);
    for (int i = 0; i < R; ++i) x[i] = eq.strategies[0][i].get_d();
    for (int j = 0; j < C; ++j) y[j] = eq.strategies[1][j].get_d();
    bool ok = true;
    const int m = static_cast<int>(sup[0].size());
    for (int it = 0; it < 20000 && ok; ++it) {
      auto q = state_q(game, s, values);
      double change = 0;
      if (m > 1) {
        for (int who = 0; who < 2 && ok; ++who) {
          // The other player's mixture makes `who` indifferent over its support.
          const auto& own = sup[who];
          const auto& oth = sup[1 - who];
          std::vector<Rational> A(static_cast<std::size_t>(m + 1) * (m + 1)), B(m + 1);
          for (int r = 0; r < m; ++r) {
            for (int c = 0; c < m; ++c) {
              int row = who == 0 ? own[r] : oth[c], col = who == 0 ? oth[c] : own[r];
              A[static_cast<std::size_t>(r) * (m + 1) + c] =
                  rational_from_double(q[(static_cast<std::size_t>(row) * C + col) * 2 + who]);
            }
            A[static_cast<std::size_t>(r) * (m + 1) + m] = -1;
          }
          for (int c = 0; c < m; ++c) A[static_cast<std::size_t>(m) * (m + 1) + c] = 1;
          B[m] = 1;
          auto sol = solve_exact(std::move(A), std::move(B), m + 1, 1);
          if (!sol) {
            ok = false;
            break;
          }
          auto& target = who == 0 ? y : x;
          std::fill(target.begin(), target.end(), 0.0);
          for (int c = 0; c < m; ++c) {
            double pr = (*sol)[c].get_d();
            if (pr < -1e-12) ok = false;
            target[oth[c]] = std::max(0.0, pr);
          }
        }
      }
      if (!ok) break;
      for (int p = 0; p < 2; ++p) {
        double v = 0;
        for (int i = 0; i < R; ++i)
          for (int j = 0; j < C; ++j) v += x[i] * y[j] * q[(static_cast<std::size_t>(i) * C + j) * 2 + p];
        change = std::max(change, std::abs(v - values[static_cast<std::size_t>(s) * 2 + p]));
        values[static_cast<std::size_t>(s) * 2 + p] = v;
      }
      if (change < 1e-15 * std::max(1.0, std::abs(values[static_cast<std::size_t>(s) * 2]))) break;
    }
    if (!ok) continue;
    StationaryPolicy profile = to_double(game, base.policy);
    for (int i = 0; i < R; ++i) profile.strategy(s, 0)[i] = x[i];
    for (int j = 0; j < C; ++j) profile.strategy(s, 1)[j] = y[j];
    Certificate cert = certify(game, profile);
    LocalEquilibrium le{
        strategies_at(game, cert.policy, s),
        {cert.values[static_cast<std::size_t>(s) * 2], cert.values[static_cast<std::size_t>(s) * 2 + 1]},
        std::move(cert)};
    out.push_back(std::move(le));
  }
  return out;
}

std::string describe_strategies(const StochasticGame& game, StateId s,
                                const std::vector<std::vector<Rational>>& strategies) {
  std::string out = "(";
  for (int p = 0; p < static_cast<int>(strategies.size()); ++p) {
    if (p) out += ", ";
    auto legal = game.legal_actions(s, p);
    std::string part;
    for (std::size_t a = 0; a < strategies[p].size(); ++a) {
      if (sgn(strategies[p][a]) == 0) continue;
      if (!part.empty()) part += " + ";
      part += game.action_names()[legal[a]];
      if (strategies[p][a] != 1) part += " " + to_string(strategies[p][a]);
    }
    out += part;
  }
  return out + ")";
}

std::string describe_support(const StochasticGame& game, StateId s,
                             const std::vector<std::vector<double>>& strategies, double tolerance) {
  std::string out = "(";
  for (int p = 0; p < static_cast<int>(strategies.size()); ++p) {
    if (p) out += ", ";
    auto legal = game.legal_actions(s, p);
    std::string part;
    for (std::size_t a = 0; a < strategies[p].size(); ++a) {
      if (strategies[p][a] <= tolerance) continue;
      if (!part.empty()) part += "+";
      part += game.action_names()[legal[a]];
    }
    out += part;
  }
  return out + ")";
}

}  // namespace nashgrid
