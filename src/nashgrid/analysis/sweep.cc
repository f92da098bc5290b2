#include "nashgrid/analysis/sweep.h"

#include <algorithm>
#include <iterator>

#include "nashgrid/analysis/certificate.h"
#include "nashgrid/analysis/equilibrium_search.h"
#include "nashgrid/analysis/nash_value_iteration.h"
#include "nashgrid/analysis/policy_evaluation.h"
#include "nashgrid/analysis/stage_table.h"
#include "nashgrid/core/byte_pack.h"
#include "nashgrid/core/distributed.h"
#include "nashgrid/core/error.h"
#include "nashgrid/equilibrium/bimatrix.h"
#include "nashgrid/equilibrium/vertex_enumeration.h"

namespace nashgrid {

std::vector<Rational> sweep_grid(const Rational& from, const Rational& to, const Rational& step) {
  if (sgn(step) <= 0) throw InputError({"", 0, 0, "--param"}, "the step must be positive");
  if (to < from) throw InputError({"", 0, 0, "--param"}, "FROM must not exceed TO");
  Rational count = (to - from) / step;
  if (count > 100000) throw InputError({"", 0, 0, "--param"}, "more than 100000 sweep points");
  std::vector<Rational> grid;
  for (Rational x = from; x <= to; x += step) grid.push_back(x);
  return grid;
}

namespace {

// The extreme stage equilibria of the exact Nash Q table at one state.
struct StageSet {
  std::vector<std::string> described, supports;
  std::string key;    // the sorted support patterns: what a change of the set is
  std::string knife;  // the same with each equilibrium's best-response sets: ties show here
};

std::string joined_sorted(std::vector<std::string> parts) {
  std::sort(parts.begin(), parts.end());
  std::string out;
  for (const auto& p : parts) out += (out.empty() ? "" : " | ") + p;
  return out;
}

StageSet stage_set(const StochasticGame& game, const std::vector<Rational>& values, StateId s) {
  StageSet out;
  const std::size_t n = static_cast<std::size_t>(game.num_players());
  if (n != 2 || game.is_terminal(s) || values.size() != static_cast<std::size_t>(game.num_states()) * n)
    return out;
  const auto q = state_q_exact(game, s, values);
  const int R = game.num_actions(s, 0), C = game.num_actions(s, 1);
  Bimatrix<Rational> bm(R, C);
  for (int i = 0; i < R; ++i)
    for (int j = 0; j < C; ++j) {
      bm.A(i, j) = q[(static_cast<std::size_t>(i) * C + j) * 2];
      bm.B(i, j) = q[(static_cast<std::size_t>(i) * C + j) * 2 + 1];
    }
  std::vector<std::string> knives;
  for (const auto& e : extreme_equilibria(bm)) {
    out.described.push_back(describe_strategies(game, s, e.strategies));
    std::vector<std::vector<double>> positive(2);
    for (int p = 0; p < 2; ++p)
      for (const auto& x : e.strategies[p]) positive[p].push_back(sgn(x) > 0 ? 1.0 : 0.0);
    out.supports.push_back(describe_support(game, s, positive, 0.5));
    // Each player's best responses to the other's strategy, exactly.
    std::vector<std::vector<double>> best(2);
    for (int p = 0; p < 2; ++p) {
      const int own = p == 0 ? R : C, other = p == 0 ? C : R;
      std::vector<Rational> pay(own);
      for (int a = 0; a < own; ++a)
        for (int b = 0; b < other; ++b) pay[a] += e.strategies[1 - p][b] * (p == 0 ? bm.A(a, b) : bm.B(b, a));
      const Rational top = *std::max_element(pay.begin(), pay.end());
      for (int a = 0; a < own; ++a) best[p].push_back(pay[a] == top ? 1.0 : 0.0);
    }
    knives.push_back(out.supports.back() + " best " + describe_support(game, s, best, 0.5));
  }
  out.key = joined_sorted(out.supports);
  out.knife = joined_sorted(knives);
  return out;
}

// The pure joint actions at s that are equilibria of s's stage game when s's own value is the
// one they give (s repeats after a collision or a failed move), every other state's value held
// at the profile's. When play from s's successors never returns to s except through s itself,
// Q(s; v) is affine in v(s) with slope beta P(stay | joint): v(s) = Q0(joint) / (1 - slope).
// Otherwise each joint action's profile is evaluated exactly as a whole.
StageSet repeated_set(const StochasticGame& game, const ExactPolicy& base,
                      const std::vector<Rational>& values, StateId s) {
  StageSet out;
  const int n = game.num_players();
  if (n != 2 || game.is_terminal(s) || values.size() != static_cast<std::size_t>(game.num_states()) * n)
    return out;
  const int J = game.num_joint_actions(s);
  bool returns = false;
  for (int j = 0; j < J && !returns; ++j)
    for (const Transition& tr : game.transitions(s, j))
      if (tr.next != s && !game.is_terminal(tr.next))
        for (StateId r : reachable_states(game, base, tr.next)) returns = returns || r == s;
  std::vector<Rational> v0 = values, v1 = values;
  for (int p = 0; p < n; ++p) {
    v0[static_cast<std::size_t>(s) * n + p] = 0;
    v1[static_cast<std::size_t>(s) * n + p] = 1;
  }
  const auto q0 = state_q_exact(game, s, v0), q1 = state_q_exact(game, s, v1);
  std::vector<std::string> knives;
  for (int j = 0; j < J; ++j) {
    const auto local = game.local_actions(s, j);
    std::vector<Rational> q;
    ExactPolicy pi = base;
    for (int p = 0; p < n; ++p) {
      auto st = pi.strategy(s, p);
      for (int a = 0; a < static_cast<int>(st.size()); ++a) st[a] = a == local[p] ? 1 : 0;
    }
    if (!returns) {
      const Rational slope = q1[static_cast<std::size_t>(j) * n] - q0[static_cast<std::size_t>(j) * n];
      if (slope >= 1) continue;  // never leaves s and pays nothing discounted: no fixed point
      std::vector<Rational> vs = values;
      for (int p = 0; p < n; ++p)
        vs[static_cast<std::size_t>(s) * n + p] = q0[static_cast<std::size_t>(j) * n + p] / (1 - slope);
      q = state_q_exact(game, s, vs);
    } else {
      q = state_q_exact(game, s, evaluate_policy_exact(game, pi));
    }
    std::string status;
    bool equilibrium = true;
    for (int p = 0; p < n; ++p) {
      const Rational mine = q[static_cast<std::size_t>(j) * n + p];
      // Which deviations tie with the held action: one more tie marks an edge of the set.
      std::string ties = "/";
      for (int a = 0; a < game.num_actions(s, p); ++a) {
        if (a == local[p]) continue;
        auto dev = local;
        dev[p] = a;
        const Rational gain = q[static_cast<std::size_t>(game.joint_index(s, dev)) * n + p] - mine;
        if (sgn(gain) > 0) equilibrium = false;
        if (sgn(gain) == 0) ties += std::to_string(a) + ",";
      }
      status += ties;
    }
    if (!equilibrium) continue;
    std::vector<std::vector<Rational>> pure(2);
    std::vector<std::vector<double>> positive(2);
    for (int p = 0; p < n; ++p)
      for (int a = 0; a < game.num_actions(s, p); ++a) {
        pure[p].push_back(a == local[p] ? 1 : 0);
        positive[p].push_back(a == local[p] ? 1.0 : 0.0);
      }
    out.described.push_back(describe_strategies(game, s, pure) + " worth " +
                            to_string(q[static_cast<std::size_t>(j) * n]) + ", " +
                            to_string(q[static_cast<std::size_t>(j) * n + 1]));
    out.supports.push_back(describe_support(game, s, positive, 0.5));
    knives.push_back(out.supports.back() + " " + status);
  }
  out.key = joined_sorted(out.supports);
  out.knife = joined_sorted(knives);
  return out;
}

struct Evaluated {
  SweepPoint point;
  StationaryPolicy policy;
  std::vector<StateId> states;
  std::vector<StageSet> sets;      // per listed state: of the exact Nash Q table
  std::vector<StageSet> repeated;  // per listed state: pure, with the state's own value
};

std::vector<StateId> resolve_states(const StochasticGame& game, const std::vector<std::string>& labels) {
  std::vector<StateId> ids;
  if (labels.empty()) return {game.start_state()};
  for (const auto& l : labels) {
    auto s = game.find_state_by_label(l);
    if (!s) throw InputError({"", 0, 0, "--state"}, "no state " + l + " in this scenario");
    ids.push_back(*s);
  }
  return ids;
}

Evaluated evaluate(const std::function<StochasticGame(const Rational&)>& make_game, const SweepOptions& o,
                   const Rational& value) {
  StochasticGame game = make_game(value);
  NashValueIterationOptions vio;
  vio.selection = o.selection;
  vio.max_iterations = 200000;
  auto r = nash_value_iteration(game, vio);
  Certificate c = certify(game, r.policy);
  Evaluated e{SweepPoint{}, r.policy, resolve_states(game, o.states), {}, {}};
  e.point.value = value;
  e.point.certified = c.certified();
  const int n = game.num_players();
  for (int p = 0; p < n; ++p)
    e.point.start_values.push_back(r.values[static_cast<std::size_t>(game.start_state()) * n + p]);
  const std::vector<Rational> exact_values = c.values.to_vector();
  for (StateId s : e.states) {
    std::vector<std::vector<double>> st;
    std::vector<std::vector<Rational>> ex;
    for (int p = 0; p < n; ++p) {
      auto a = r.policy.strategy(s, p);
      st.emplace_back(a.begin(), a.end());
      auto b = c.policy.strategy(s, p);
      ex.emplace_back(b.begin(), b.end());
    }
    e.point.support.push_back(describe_support(game, s, st));
    e.point.equilibrium.push_back(describe_strategies(game, s, ex));
    std::vector<double> v;
    for (int p = 0; p < n; ++p) v.push_back(r.values[static_cast<std::size_t>(s) * n + p]);
    e.point.state_values.push_back(v);
    e.sets.push_back(stage_set(game, exact_values, s));
    e.point.stage_equilibria.push_back(e.sets.back().described);
    e.point.stage_supports.push_back(e.sets.back().supports);
    e.repeated.push_back(repeated_set(game, c.policy, exact_values, s));
    e.point.repeated_equilibria.push_back(e.repeated.back().described);
    e.point.repeated_supports.push_back(e.repeated.back().supports);
  }
  return e;
}

// Under mpirun a rank's evaluated grid points go to the other ranks in this form.
std::string pack(const Evaluated& e) {
  BytePacker p;
  const SweepPoint& pt = e.point;
  p.put(pt.value.get_str(62));
  p.put(pt.start_values);
  p.put(pt.equilibrium);
  p.put(pt.support);
  p.put(pt.state_values);
  p.put<char>(pt.certified ? 1 : 0);
  for (const auto* v :
       {&pt.stage_equilibria, &pt.stage_supports, &pt.repeated_equilibria, &pt.repeated_supports})
    p.put(*v);
  std::vector<double> probs;
  for (StateId s = 0; s < e.policy.num_states(); ++s) {
    auto st = e.policy.state_strategies(s);
    probs.insert(probs.end(), st.begin(), st.end());
  }
  p.put(probs);
  p.put(e.states);
  for (const auto* sets : {&e.sets, &e.repeated}) {
    p.put<std::uint64_t>(sets->size());
    for (const StageSet& x : *sets) {
      p.put(x.described);
      p.put(x.supports);
      p.put(x.key);
      p.put(x.knife);
    }
  }
  return p.take();
}

Evaluated unpack(const std::string& bytes, const std::function<StochasticGame(const Rational&)>& make_game) {
  ByteReader r(bytes);
  Rational value;
  value.set_str(r.get<std::string>(), 62);
  const StochasticGame game = make_game(value);  // for the profile's shape
  Evaluated e{SweepPoint{}, StationaryPolicy(game), {}, {}, {}};
  SweepPoint& pt = e.point;
  pt.value = value;
  r.get(pt.start_values);
  r.get(pt.equilibrium);
  r.get(pt.support);
  r.get(pt.state_values);
  pt.certified = r.get<char>() != 0;
  for (auto* v : {&pt.stage_equilibria, &pt.stage_supports, &pt.repeated_equilibria, &pt.repeated_supports})
    r.get(*v);
  const auto probs = r.get<std::vector<double>>();
  std::size_t at = 0;
  for (StateId s = 0; s < game.num_states(); ++s) {
    auto st = e.policy.state_strategies(s);
    std::copy(probs.begin() + static_cast<std::ptrdiff_t>(at),
              probs.begin() + static_cast<std::ptrdiff_t>(at + st.size()), st.begin());
    at += st.size();
  }
  r.get(e.states);
  for (auto* sets : {&e.sets, &e.repeated}) {
    sets->resize(r.get<std::uint64_t>());
    for (StageSet& x : *sets) {
      r.get(x.described);
      r.get(x.supports);
      r.get(x.key);
      r.get(x.knife);
    }
  }
  return e;
}

// Exact at `value`, and some action off the support at s is exactly as good as the support:
// the knife edge on which an equilibrium appears or disappears.
bool exact_with_tie(const StochasticGame& game, const StationaryPolicy& policy, StateId s) {
  Certificate c = certify(game, policy);
  if (c.status != Certificate::Status::kExact) return false;
  for (int p = 0; p < game.num_players(); ++p) {
    auto gains = deviation_gains(game, c.policy, c.values, s, p);
    auto st = c.policy.strategy(s, p);
    for (std::size_t a = 0; a < gains.size(); ++a)
      if (sgn(st[a]) == 0 && sgn(gains[a]) == 0) return true;
  }
  return false;
}

std::vector<std::string> minus(const std::vector<std::string>& a, const std::vector<std::string>& b) {
  std::vector<std::string> x = a, y = b, out;
  std::sort(x.begin(), x.end());
  std::sort(y.begin(), y.end());
  std::set_difference(x.begin(), x.end(), y.begin(), y.end(), std::back_inserter(out));
  return out;
}

std::string listed(const std::vector<std::string>& v) {
  std::string out;
  for (std::size_t k = 0; k < v.size(); ++k) out += (k == 0 ? "" : k + 1 == v.size() ? " and " : ", ") + v[k];
  return out;
}

// Between neighbouring grid points whose sets differ, bisection (exact rational midpoints)
// finds where the set leaves the left one; the search then goes on from there to the right
// point, so that several changes between two grid points are all found (up to 8).
void locate_set_changes(const std::function<StochasticGame(const Rational&)>& make_game,
                        const SweepOptions& o, const std::vector<Evaluated>& evals, bool repeated,
                        std::vector<SetThreshold>& found) {
  auto set_of = [repeated](const Evaluated& e, std::size_t k) -> const StageSet& {
    return repeated ? e.repeated[k] : e.sets[k];
  };
  const Rational tol = rational_from_double(o.locate_tolerance);
  for (std::size_t k = 0; k < (evals.empty() ? 0 : evals[0].states.size()); ++k) {
    for (std::size_t i = 0; i + 1 < evals.size(); ++i) {
      const StageSet& right = set_of(evals[i + 1], k);
      Rational lo = evals[i].point.value;
      StageSet lo_set = set_of(evals[i], k);
      for (int changes = 0; lo_set.key != right.key && changes < 8; ++changes) {
        Rational a = lo, b = evals[i + 1].point.value;
        StageSet a_set = lo_set, b_set = right;
        while (b - a > tol) {
          Rational mid = (a + b) / 2;
          Evaluated e = evaluate(make_game, o, mid);
          if (set_of(e, k).key == lo_set.key) {
            a = mid;
            a_set = set_of(e, k);
          } else {
            b = mid;
            b_set = set_of(e, k);
          }
        }
        SetThreshold t;
        t.param = o.param;
        t.state = make_game(a).state_label(evals[i].states[k]);
        t.appeared = minus(b_set.supports, a_set.supports);
        t.vanished = minus(a_set.supports, b_set.supports);
        t.value = Rational((a + b) / 2).get_d();
        Rational cand = simplest_rational_between(a, b);
        try {
          Evaluated e = evaluate(make_game, o, cand);
          if (set_of(e, k).knife != a_set.knife && set_of(e, k).knife != b_set.knife) {
            t.exact = cand;
            t.value = cand.get_d();
          }
        } catch (const Error&) {
          // The candidate is outside what the scenario accepts: leave the threshold inexact.
        }
        std::string where = t.exact ? to_string(*t.exact) : std::to_string(t.value);
        std::string what;
        if (!t.appeared.empty()) what += "gain " + listed(t.appeared);
        if (!t.vanished.empty())
          what += (what.empty() ? "" : " and ") + std::string("lose ") + listed(t.vanished);
        if (what.empty()) what = "change";
        t.change = "at state " + t.state + ", as " + o.param + " rises past " + where + ", the " +
                   (repeated ? "pure stage equilibria with the state's own value as the unknown "
                             : "stage equilibria of the exact Nash Q table ") +
                   what;
        found.push_back(std::move(t));
        lo = b;
        lo_set = b_set;
      }
    }
  }
}

}  // namespace

SweepResult sweep(const std::function<StochasticGame(const Rational&)>& make_game, const SweepOptions& o) {
  SweepResult out;
  std::vector<Evaluated> evals;
  const std::vector<Rational> grid = sweep_grid(o.from, o.to, o.step);
  Communicator& ranks = current_communicator();
  if (ranks.size() == 1) {
    for (const Rational& x : grid) evals.push_back(evaluate(make_game, o, x));
  } else {
    // Under mpirun: each rank evaluates its block of the grid, every point reaches every rank
    // (the bisections below then run on every rank alike, each step shared by levels).
    for (const std::string& bytes : share_items(
             ranks, grid.size(), [&](std::size_t i) { return pack(evaluate(make_game, o, grid[i])); }))
      evals.push_back(unpack(bytes, make_game));
  }
  for (const Evaluated& e : evals) out.points.push_back(e.point);
  const Rational tol = rational_from_double(o.locate_tolerance);
  for (std::size_t i = 0; i + 1 < evals.size(); ++i) {
    for (std::size_t k = 0; k < evals[i].states.size(); ++k) {
      const std::string& before = evals[i].point.support[k];
      const std::string& after = evals[i + 1].point.support[k];
      if (before == after) continue;
      Rational lo = evals[i].point.value, hi = evals[i + 1].point.value;
      StationaryPolicy lo_pol = evals[i].policy, hi_pol = evals[i + 1].policy;
      while (hi - lo > tol) {
        Rational mid = (lo + hi) / 2;
        Evaluated e = evaluate(make_game, o, mid);
        if (e.point.support[k] == before) {
          lo = mid;
          lo_pol = e.policy;
        } else {
          hi = mid;
          hi_pol = e.policy;
        }
      }
      Threshold t;
      t.param = o.param;
      t.before = before;
      t.after = after;
      StochasticGame g_lo = make_game(lo);
      StateId s = evals[i].states[k];
      t.state = g_lo.state_label(s);
      Rational cand = simplest_rational_between(lo, hi);
      t.value = Rational((lo + hi) / 2).get_d();
      try {
        StochasticGame g = make_game(cand);
        bool both = certify(g, lo_pol).status == Certificate::Status::kExact &&
                    certify(g, hi_pol).status == Certificate::Status::kExact;
        if (both && (exact_with_tie(g, lo_pol, s) || exact_with_tie(g, hi_pol, s))) {
          t.exact = cand;
          t.value = cand.get_d();
        }
      } catch (const Error&) {
        // The candidate is outside what the scenario accepts: leave the threshold inexact.
      }
      std::string where = t.exact ? to_string(*t.exact) : std::to_string(t.value);
      t.change = "at state " + t.state + " the equilibrium changes from " + before + " to " + after + " as " +
                 o.param + " rises past " + where;
      out.thresholds.push_back(std::move(t));
    }
  }
  locate_set_changes(make_game, o, evals, false, out.set_thresholds);
  locate_set_changes(make_game, o, evals, true, out.repeated_thresholds);
  return out;
}

ForcedPlay forced_play(const StochasticGame& game, const SelectionRule& rule, const std::string& label,
                       const std::vector<std::string>& actions) {
  auto sid = game.find_state_by_label(label);
  if (!sid) throw InputError({"", 0, 0, "--play"}, "no state " + label + " in this scenario");
  const StateId s = *sid;
  const int n = game.num_players();
  if (static_cast<int>(actions.size()) != n)
    throw InputError({"", 0, 0, "--play"}, "give one action per robot (" + std::to_string(n) + ")");
  if (game.is_terminal(s)) throw InputError({"", 0, 0, "--play"}, "state " + label + " is terminal");
  NashValueIterationOptions vio;
  vio.selection = rule;
  vio.max_iterations = 200000;
  auto r = nash_value_iteration(game, vio);
  ExactPolicy pi = certify(game, r.policy).policy;
  for (int p = 0; p < n; ++p) {
    auto legal = game.legal_actions(s, p);
    int chosen = -1;
    for (int a = 0; a < static_cast<int>(legal.size()); ++a)
      if (game.action_names()[legal[a]] == actions[p]) chosen = a;
    if (chosen < 0)
      throw InputError({"", 0, 0, "--play"}, actions[p] + " is not a legal move of robot " +
                                                 std::to_string(p + 1) + " in state " + label);
    auto st = pi.strategy(s, p);
    for (int a = 0; a < static_cast<int>(st.size()); ++a) st[a] = a == chosen ? 1 : 0;
  }
  auto values = evaluate_policy_exact(game, pi);
  ForcedPlay out;
  for (int p = 0; p < n; ++p) {
    auto gains = deviation_gains(game, pi, values, s, p);
    out.gains.push_back(*std::max_element(gains.begin(), gains.end()));  // >= 0: the held action gains 0
    out.values.push_back(values[static_cast<std::size_t>(s) * n + p]);
  }
  return out;
}

namespace {
// Each player's largest exact one-shot deviation gain at s when `actions` are played there.
std::vector<Rational> forced_gains(const StochasticGame& game, const SelectionRule& rule,
                                   const std::string& label, const std::vector<std::string>& actions) {
  return forced_play(game, rule, label, actions).gains;
}

}  // namespace

std::vector<ForcedPlayThreshold> forced_play_thresholds(
    const std::function<StochasticGame(const Rational&)>& make_game, const SweepOptions& o,
    const std::string& state, const std::vector<std::string>& actions) {
  std::vector<ForcedPlayThreshold> out;
  auto grid = sweep_grid(o.from, o.to, o.step);
  // Under mpirun each rank takes its block of the grid (share_items).
  std::vector<std::vector<Rational>> gains;
  for (const std::string& bytes : share_items(current_communicator(), grid.size(), [&](std::size_t i) {
         std::vector<std::string> exact;
         for (const Rational& g : forced_gains(make_game(grid[i]), o.selection, state, actions))
           exact.push_back(g.get_str(62));
         BytePacker p;
         p.put(exact);
         return p.take();
       })) {
    ByteReader r(bytes);
    gains.emplace_back();
    for (const std::string& g : r.get<std::vector<std::string>>()) gains.back().emplace_back(g, 62);
  }
  const Rational tol = rational_from_double(o.locate_tolerance);
  std::string play = "(";
  for (std::size_t k = 0; k < actions.size(); ++k) play += (k ? ", " : "") + actions[k];
  play += ")";
  for (std::size_t i = 0; i + 1 < grid.size(); ++i)
    for (int p = 0; p < static_cast<int>(gains[i].size()); ++p) {
      const bool lo_dev = sgn(gains[i][p]) > 0, hi_dev = sgn(gains[i + 1][p]) > 0;
      if (lo_dev == hi_dev) continue;
      Rational lo = grid[i], hi = grid[i + 1];
      while (hi - lo > tol) {
        Rational mid = (lo + hi) / 2;
        bool dev = sgn(forced_gains(make_game(mid), o.selection, state, actions)[p]) > 0;
        (dev == lo_dev ? lo : hi) = mid;
      }
      ForcedPlayThreshold t;
      t.param = o.param;
      t.player = p;
      t.value = Rational((lo + hi) / 2).get_d();
      Rational cand = simplest_rational_between(lo, hi);
      try {
        if (sgn(forced_gains(make_game(cand), o.selection, state, actions)[p]) == 0) {
          t.exact = cand;
          t.value = cand.get_d();
        }
      } catch (const Error&) {
      }
      std::string where = t.exact ? to_string(*t.exact) : std::to_string(t.value);
      t.change = "with " + play + " played at " + state + ", robot " + std::to_string(p + 1) +
                 (lo_dev ? " stops gaining by a deviation" : " starts gaining by a deviation") + " as " +
                 o.param + " rises past " + where;
      out.push_back(std::move(t));
    }
  return out;
}

}  // namespace nashgrid
