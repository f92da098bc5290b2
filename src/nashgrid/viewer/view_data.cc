#include "nashgrid/viewer/view_data.h"

#include <cmath>
#include <deque>
#include <functional>
#include <map>
#include <unordered_map>

#include "nashgrid/analysis/stage_table.h"
#include "nashgrid/core/atomic_file.h"
#include "nashgrid/core/error.h"

namespace nashgrid {
namespace {

using json = nlohmann::ordered_json;

// Decimals in the page: 6 significant digits are plenty to read; exact values travel as text.
double rounded(double x) {
  if (x == 0 || !std::isfinite(x)) return x;
  const double scale = std::pow(10.0, 5 - std::floor(std::log10(std::abs(x))));
  return std::round(x * scale) / scale;
}

// The step equilibrium_path takes from s: the most probable joint action (lowest index on
// ties) and its most probable outcome (first on ties).
std::pair<int, int> path_step(const StochasticGame& g, const ExactPolicy& policy, StateId s) {
  int joint = -1;
  Rational best = -1;
  for (int j = 0; j < g.num_joint_actions(s); ++j) {
    Rational pj = policy.joint_probability(g, s, j);
    if (pj > best) best = pj, joint = j;
  }
  int outcome = 0;
  Rational best_out = -1;
  auto ts = g.transitions(s, joint);
  for (std::size_t k = 0; k < ts.size(); ++k)
    if (g.outcome_kind(ts[k].kind).prob_exact > best_out)
      best_out = g.outcome_kind(ts[k].kind).prob_exact, outcome = static_cast<int>(k);
  return {joint, outcome};
}

class Builder {
 public:
  Builder(const ViewInput& in, const ViewLimits& limits)
      : in_(in), g_(*in.game), sc_(*in.scenario), lim_(limits) {}

  json build();

 private:
  int add(StateId s) {
    auto [it, fresh] = local_.emplace(s, static_cast<int>(order_.size()));
    if (fresh) order_.push_back(s);
    return it->second;
  }
  int local_of(StateId s) const {
    auto it = local_.find(s);
    return it == local_.end() ? -1 : it->second;
  }
  StateId path_next(StateId s) const {
    auto [j, o] = path_step(g_, in_.certificate->policy, s);
    return g_.transitions(s, j)[o].next;
  }
  int outcome_set(StateId s, int joint);
  void choose_states();
  json map_json() const;
  json table_json(StateId s) const;

  const ViewInput& in_;
  const StochasticGame& g_;
  const Scenario& sc_;
  ViewLimits lim_;
  std::unordered_map<StateId, int> local_;
  std::vector<StateId> order_;
  std::vector<StateId> priority_;  // who gets a Q table first
  std::map<std::pair<StateId, int>, int> set_index_;
  json sets_ = json::array();
  bool all_ = false;
};

int Builder::outcome_set(StateId s, int joint) {
  auto [it, fresh] = set_index_.emplace(std::make_pair(s, joint), static_cast<int>(sets_.size()));
  if (!fresh) return it->second;
  const int n = g_.num_players();
  auto ts = g_.transitions(s, joint);
  json set;
  set["s"] = local_of(s);
  set["j"] = joint;
  json outs = json::array();
  for (std::size_t k = 0; k < ts.size(); ++k) {
    StepMarks m = step_marks(sc_, g_, s, joint, static_cast<int>(k));
    if (k == 0) {
      set["a"] = m.actions;
      set["t"] = m.target;
      set["c"] = m.contest ? 1 : 0;
    }
    int bounced = 0, failed = 0;
    for (int p = 0; p < n; ++p) bounced |= m.bounced[p] ? 1 << p : 0, failed |= m.failed[p] ? 1 << p : 0;
    const OutcomeKind& kind = g_.outcome_kind(ts[k].kind);
    json rewards = json::array();
    for (double r : kind.reward) rewards.push_back(rounded(r));
    outs.push_back({local_of(ts[k].next), m.next, to_string(kind.prob_exact), rewards, bounced, failed});
  }
  set["o"] = outs;
  sets_.push_back(set);
  return it->second;
}

void Builder::choose_states() {
  const StateId S = g_.num_states();
  all_ = S <= lim_.max_states;
  std::vector<StateId> wanted{g_.start_state()};
  if (in_.certificate)
    for (StateId s = g_.start_state(), k = 0; k < lim_.max_path && !g_.is_terminal(s); ++k) {
      s = path_next(s);
      wanted.push_back(s);
    }
  for (StateId s : in_.extra_states) wanted.push_back(s);
  for (const auto& e : in_.episodes) {
    wanted.push_back(e.start);
    for (const auto& st : e.steps) wanted.push_back(st.state);
    wanted.push_back(e.final_state(g_));
  }
  if (all_) {
    for (StateId s = 0; s < S; ++s) add(s);
  } else {
    // Episodes are always carried whole; equilibrium paths from the carried states are
    // followed, breadth first, while the budget lasts.
    for (StateId s : wanted) add(s);
    if (in_.certificate) {
      std::deque<StateId> queue(order_.begin(), order_.end());
      while (!queue.empty() && static_cast<std::int64_t>(order_.size()) < lim_.max_states) {
        StateId s = queue.front();
        queue.pop_front();
        if (g_.is_terminal(s)) continue;
        StateId nx = path_next(s);
        if (local_of(nx) < 0) {
          add(nx);
          queue.push_back(nx);
        }
      }
    }
  }
  std::vector<char> seen(S, 0);
  for (StateId s : wanted)
    if (!seen[s]) seen[s] = 1, priority_.push_back(s);
  for (StateId s : order_)
    if (!seen[s]) seen[s] = 1, priority_.push_back(s);
}

json Builder::map_json() const {
  MapLayout L = map_layout(sc_);
  json m;
  m["kind"] = to_string(sc_.topology.kind());
  m["width"] = L.width;
  m["height"] = L.height;
  m["unit"] = L.unit;
  json labels = json::array(), x = json::array(), y = json::array(), blocked = json::array();
  for (int c = 0; c < sc_.topology.num_cells(); ++c) {
    labels.push_back(sc_.topology.cell(c).label);
    x.push_back(std::round(L.centre[c][0] * 10) / 10);
    y.push_back(std::round(L.centre[c][1] * 10) / 10);
    blocked.push_back(sc_.topology.cell(c).blocked ? 1 : 0);
  }
  m["label"] = labels;
  m["x"] = x;
  m["y"] = y;
  m["blocked"] = blocked;
  return m;
}

json Builder::table_json(StateId s) const {
  const int n = g_.num_players();
  StageTable t = stage_table(g_, *in_.certificate, s);
  json o;
  json q = json::array();
  for (const auto& x : t.q) q.push_back(to_string(x));
  o["q"] = q;
  json eqs = json::array();
  for (std::size_t k = 0; k < t.equilibria.size(); ++k) {
    const auto& e = t.equilibria[k];
    json st = json::array();
    for (const auto& x : e.strategies) {
      json row = json::array();
      for (const auto& p : x) row.push_back(rounded(nearest_double(p)));
      st.push_back(row);
    }
    json pay = json::array();
    for (const auto& p : e.payoffs) pay.push_back(to_string(p));
    eqs.push_back({{"t", describe_strategies(g_, s, e.strategies)},
                   {"p", pay},
                   {"s", st},
                   {"c", static_cast<int>(k) == t.chosen}});
  }
  o["eq"] = eqs;
  json v = json::array();
  for (const auto& x : t.values) v.push_back(to_string(x));
  o["v"] = v;
  o["ok"] = t.certified;
  if (!in_.learned_q.empty() && in_.learned_known[s]) {
    json lq = json::array();
    double dist = 0;
    for (int j = 0; j < g_.num_joint_actions(s); ++j)
      for (int p = 0; p < n; ++p) {
        double x = in_.learned_q[(g_.joint_offset(s) + j) * n + p];
        lq.push_back(rounded(x));
        dist = std::max(dist, std::abs(x - nearest_double(t.q[static_cast<std::size_t>(j) * n + p])));
      }
    o["lq"] = lq;
    o["dist"] = rounded(dist);
  }
  return o;
}

json Builder::build() {
  const int n = g_.num_players();
  choose_states();
  json j;
  j["format"] = "nashgrid-view/1";
  j["scenario"] = sc_.name;
  j["description"] = sc_.description;
  j["actions"] = g_.action_names();
  j["map"] = map_json();
  json robots = json::array();
  for (int p = 0; p < n; ++p)
    robots.push_back(
        {{"name", sc_.robots[p].name}, {"colour", robot_colour(p)}, {"goals", sc_.robots[p].goals}});
  j["robots"] = robots;
  j["totalStates"] = g_.num_states();
  j["start"] = local_of(g_.start_state());
  json pos = json::array(), term = json::array(), legal = json::array(), ids = json::array();
  for (StateId s : order_) {
    for (int c : g_.positions(s)) pos.push_back(c);
    term.push_back(g_.is_terminal(s) ? 1 : 0);
    json l = json::array();
    for (int p = 0; p < n; ++p) {
      auto a = g_.legal_actions(s, p);
      l.push_back(std::vector<int>(a.begin(), a.end()));
    }
    legal.push_back(l);
    ids.push_back(s);
  }
  j["states"] = {{"pos", pos}, {"term", term}, {"legal", legal}, {"id", all_ ? json(nullptr) : ids}};
  std::int64_t tables = 0;
  if (in_.certificate) {
    const Certificate& cert = *in_.certificate;
    json play = json::array();
    for (StateId s : order_) {
      if (g_.is_terminal(s)) {
        play.push_back(nullptr);
        continue;
      }
      auto [joint, outcome] = path_step(g_, cert.policy, s);
      std::vector<std::vector<Rational>> st;
      bool mixed = false;
      for (int p = 0; p < n; ++p) {
        auto x = cert.policy.strategy(s, p);
        st.emplace_back(x.begin(), x.end());
        for (const auto& v : x) mixed = mixed || (sgn(v) > 0 && v != 1);
      }
      json strategies = 0;
      if (mixed) {
        strategies = json::array();
        for (const auto& x : st) {
          json row = json::array();
          for (const auto& v : x) row.push_back(rounded(nearest_double(v)));
          strategies.push_back(row);
        }
      }
      play.push_back({outcome_set(s, joint), outcome, describe_strategies(g_, s, st), strategies});
    }
    j["play"] = play;
    json tab = json::object();
    for (StateId s : priority_) {
      if (tables >= lim_.max_tables) break;
      if (g_.is_terminal(s)) continue;
      tab[std::to_string(local_of(s))] = table_json(s);
      ++tables;
    }
    j["tables"] = tab;
    std::vector<std::string> start_values;
    for (int p = 0; p < n; ++p)
      start_values.push_back(to_string(cert.values[static_cast<std::size_t>(g_.start_state()) * n + p]));
    j["equilibrium"] = {{"rule", in_.rule},
                        {"status", Certificate::status_name(cert.status)},
                        {"summary", cert.summary(g_)},
                        {"startValues", start_values}};
    if (!in_.learned_name.empty()) j["learned"] = in_.learned_name;
  } else {
    j["play"] = nullptr;
    j["tables"] = json::object();
    j["equilibrium"] = nullptr;
  }
  json episodes = json::array();
  for (const auto& e : in_.episodes) {
    json steps = json::array();
    for (const auto& st : e.steps) steps.push_back({outcome_set(st.state, st.joint), st.outcome});
    json ret = json::array();
    for (double r : e.returns) ret.push_back(rounded(r));
    episodes.push_back({{"name", (e.source.empty() ? std::string("episode") : e.source + ", episode") + " " +
                                     std::to_string(e.episode) + " (" + std::to_string(e.steps.size()) +
                                     " steps" + (e.truncated ? ", cut" : "") + ")"},
                        {"start", local_of(e.start)},
                        {"steps", steps},
                        {"truncated", e.truncated},
                        {"returns", ret}});
  }
  j["episodes"] = episodes;
  j["sets"] = sets_;
  std::string note;
  if (all_)
    note = "All " + std::to_string(g_.num_states()) + " states are in this page";
  else
    note = "This map has " + std::to_string(g_.num_states()) + " states; the page carries " +
           std::to_string(order_.size()) +
           " of them (the start, the episodes, the states asked for and the equilibrium paths from them)";
  if (in_.certificate)
    note += "; Nash Q tables for " + std::to_string(tables) +
            (tables == static_cast<std::int64_t>(order_.size()) ? "" : " of them") + ".";
  else
    note += "; no equilibrium was computed (--equilibrium none).";
  j["embedded"] = {{"all", all_}, {"states", order_.size()}, {"tables", tables}, {"note", note}};
  return j;
}

}  // namespace

json view_data(const ViewInput& input, const ViewLimits& limits) { return Builder(input, limits).build(); }

void read_learned_q(const StochasticGame& game, const std::string& file, std::vector<double>& q,
                    std::vector<char>& known, std::string& algorithm) {
  const int n = game.num_players();
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(read_file(file));
  } catch (const nlohmann::json::parse_error& e) {
    throw InputError({file, 0, 0, ""}, std::string("not JSON: ") + e.what());
  }
  q.assign(game.total_joint_actions() * n, 0.0);
  known.assign(game.num_states(), 0);
  try {
    algorithm = j.value("algorithm", "learned");
    const auto& states = j.at("states");
    for (std::size_t k = 0; k < states.size(); ++k) {
      const std::string field = "states[" + std::to_string(k) + "]";
      const auto& st = states[k];
      auto s = game.find_state_by_label(st.at("state").get<std::string>());
      if (!s) throw InputError({file, 0, 0, field + ".state"}, "no such state in this scenario");
      if (!st.contains("q")) continue;
      // q[a_1][a_2]...[player]: walk it in the game's row-major joint order.
      std::vector<double> flat;
      std::function<void(const nlohmann::json&)> walk = [&](const nlohmann::json& x) {
        if (x.is_number())
          flat.push_back(x.get<double>());
        else if (x.is_null())
          flat.push_back(std::nan(""));
        else
          for (const auto& y : x) walk(y);
      };
      walk(st["q"]);
      if (flat.size() != static_cast<std::size_t>(game.num_joint_actions(*s) * n))
        throw InputError({file, 0, 0, field + ".q"},
                         "has " + std::to_string(flat.size()) + " numbers, state " + game.state_label(*s) +
                             " needs " + std::to_string(game.num_joint_actions(*s) * n));
      std::copy(flat.begin(), flat.end(), q.begin() + static_cast<std::ptrdiff_t>(game.joint_offset(*s) * n));
      known[*s] = 1;
    }
  } catch (const nlohmann::json::exception& e) {
    throw InputError({file, 0, 0, ""}, std::string("not a q.json of nashgrid train: ") + e.what());
  }
}

}  // namespace nashgrid
