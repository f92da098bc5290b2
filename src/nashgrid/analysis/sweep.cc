#include "nashgrid/analysis/sweep.h"

#include <algorithm>

#include "nashgrid/analysis/certificate.h"
#include "nashgrid/analysis/nash_value_iteration.h"
#include "nashgrid/analysis/policy_evaluation.h"
#include "nashgrid/analysis/stage_table.h"
#include "nashgrid/core/error.h"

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

struct Evaluated {
  SweepPoint point;
  StationaryPolicy policy;
  std::vector<StateId> states;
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
  Evaluated e{SweepPoint{}, r.policy, resolve_states(game, o.states)};
  e.point.value = value;
  e.point.certified = c.certified();
  const int n = game.num_players();
  for (int p = 0; p < n; ++p)
    e.point.start_values.push_back(r.values[static_cast<std::size_t>(game.start_state()) * n + p]);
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

}  // namespace

SweepResult sweep(const std::function<StochasticGame(const Rational&)>& make_game, const SweepOptions& o) {
  SweepResult out;
  std::vector<Evaluated> evals;
  for (const Rational& x : sweep_grid(o.from, o.to, o.step)) {
    evals.push_back(evaluate(make_game, o, x));
    out.points.push_back(evals.back().point);
  }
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
  return out;
}

namespace {

// Each player's largest exact one-shot deviation gain at s when `actions` are played there.
std::vector<Rational> forced_gains(const StochasticGame& game, const SelectionRule& rule,
                                   const std::string& label, const std::vector<std::string>& actions) {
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
  std::vector<Rational> best(n);
  for (int p = 0; p < n; ++p) {
    auto gains = deviation_gains(game, pi, values, s, p);
    best[p] = *std::max_element(gains.begin(), gains.end());  // >= 0: the forced action gains 0
  }
  return best;
}

}  // namespace

std::vector<ForcedPlayThreshold> forced_play_thresholds(
    const std::function<StochasticGame(const Rational&)>& make_game, const SweepOptions& o,
    const std::string& state, const std::vector<std::string>& actions) {
  std::vector<ForcedPlayThreshold> out;
  auto grid = sweep_grid(o.from, o.to, o.step);
  std::vector<std::vector<Rational>> gains;
  for (const Rational& x : grid) gains.push_back(forced_gains(make_game(x), o.selection, state, actions));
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
