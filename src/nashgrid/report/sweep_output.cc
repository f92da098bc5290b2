#include "nashgrid/report/sweep_output.h"

#include <fmt/format.h>

#include <nlohmann/json.hpp>

namespace nashgrid {
namespace {

using json = nlohmann::ordered_json;

// "p = 1/3 = 0.333333333333: <what changes>", the line every threshold list uses.
template <class Threshold>
std::string threshold_line(const Threshold& t) {
  return fmt::format("  {} = {}{}: {}\n", t.param, t.exact ? to_string(*t.exact) + " = " : "",
                     fmt::format("{:.12g}", t.value), t.change);
}

json exact_or_null(const std::optional<Rational>& q) { return q ? json(to_string(*q)) : json(nullptr); }

// One set of equilibria at each listed state over runs of grid points where it stays the
// same, then where it changes.
std::string sets_text(const SweepReport& r, bool repeated) {
  const SweepResult& res = *r.result;
  std::string out;
  for (std::size_t k = 0; k < r.states.size(); ++k) {
    out += "\n" +
           std::string(repeated ? "Pure stage equilibria with the state's own value as the unknown at "
                                : "Stage equilibria of the exact Nash Q table at ") +
           r.states[k] + (repeated ? " (the other states' values held):\n" : " (every extreme one):\n");
    auto sup = [&](std::size_t i) -> const std::vector<std::string>& {
      return repeated ? res.points[i].repeated_supports[k] : res.points[i].stage_supports[k];
    };
    for (std::size_t i = 0; i < res.points.size();) {
      std::size_t j = i;
      while (j + 1 < res.points.size() && sup(j + 1) == sup(i)) ++j;
      std::string set;
      for (const auto& x : sup(i)) set += (set.empty() ? "" : ", ") + x;
      out += fmt::format("  {} = {}{} ({} point{}): {}\n", r.param, to_string(res.points[i].value),
                         j > i ? " .. " + to_string(res.points[j].value) : "", j - i + 1, j > i ? "s" : "",
                         set.empty() ? "none" : set);
      i = j + 1;
    }
  }
  const auto& th = repeated ? res.repeated_thresholds : res.set_thresholds;
  out +=
      "Where that set changes (located to 1e-9; exact where the simplest rational in the bracket is the "
      "knife edge):\n";
  if (th.empty()) out += "  nowhere in the range\n";
  for (const auto& t : th) out += threshold_line(t);
  return out;
}

json set_thresholds_json(const std::vector<SetThreshold>& v) {
  json st = json::array();
  for (const auto& t : v)
    st.push_back({{"param", t.param},
                  {"value", t.value},
                  {"exact", exact_or_null(t.exact)},
                  {"state", t.state},
                  {"appeared", t.appeared},
                  {"vanished", t.vanished},
                  {"change", t.change}});
  return st;
}

}  // namespace

std::string sweep_json(const SweepReport& r) {
  const SweepResult& res = *r.result;
  json root;
  root["scenario"] = r.scenario;
  root["param"] = r.param;
  root["selection"] = r.selection;
  root["states"] = r.states;
  json points = json::array();
  for (const auto& p : res.points) {
    json po;
    po["value"] = json(nearest_double(p.value));
    po["value_exact"] = to_string(p.value);
    po["start_values"] = p.start_values;
    json eqs = json::array();
    for (std::size_t k = 0; k < r.states.size(); ++k)
      eqs.push_back({{"state", r.states[k]},
                     {"equilibrium", p.equilibrium[k]},
                     {"support", p.support[k]},
                     {"values", p.state_values[k]},
                     {"stage_equilibria", p.stage_equilibria[k]},
                     {"stage_supports", p.stage_supports[k]},
                     {"repeated_state_equilibria", p.repeated_equilibria[k]}});
    po["equilibria"] = eqs;
    po["certified"] = p.certified;
    points.push_back(po);
  }
  root["points"] = points;
  json th = json::array();
  for (const auto& t : res.thresholds)
    th.push_back({{"param", t.param},
                  {"value", t.value},
                  {"exact", exact_or_null(t.exact)},
                  {"state", t.state},
                  {"before", t.before},
                  {"after", t.after},
                  {"change", t.change}});
  root["thresholds"] = th;
  root["stage_set_thresholds"] = set_thresholds_json(res.set_thresholds);
  root["repeated_set_thresholds"] = set_thresholds_json(res.repeated_thresholds);
  if (!r.play.empty()) {
    json pt = json::array();
    for (const auto& t : *r.play_thresholds)
      pt.push_back({{"param", t.param},
                    {"player", t.player + 1},
                    {"value", t.value},
                    {"exact", exact_or_null(t.exact)},
                    {"change", t.change}});
    root["play"] = r.play;
    root["play_thresholds"] = pt;
  }
  return root.dump(2) + "\n";
}

std::string sweep_text(const SweepReport& r) {
  const SweepResult& res = *r.result;
  std::string out = fmt::format("{}: sweep of {} from {} to {} step {} ({} points), selection rule {}\n",
                                r.scenario, r.param, to_string(r.from), to_string(r.to), to_string(r.step),
                                res.points.size(), r.selection);
  out += fmt::format("\n  {:>12}  {:<24}", r.param, "start values");
  for (const auto& l : r.states) out += fmt::format("  equilibrium at {:<16}", l);
  out += "\n";
  for (const auto& p : res.points) {
    std::string sv;
    for (double v : p.start_values) sv += (sv.empty() ? "" : ", ") + fmt::format("{:.6g}", v);
    out += fmt::format("  {:>12}  {:<24}", to_string(p.value), sv);
    for (const auto& e : p.equilibrium) out += fmt::format("  {:<31}", e);
    out += p.certified ? "\n" : "  (not certified)\n";
  }
  out += "\nThresholds (located to 1e-9; exact where the simplest rational in the bracket verifies):\n";
  if (res.thresholds.empty())
    out += "  none: the equilibrium at the listed states does not change in the range\n";
  for (const auto& t : res.thresholds) out += threshold_line(t);
  out += sets_text(r, false);
  out += sets_text(r, true);
  if (!r.play.empty()) {
    out += "\nConditions for " + r.play + " (that play held fixed, the rest as solved):\n";
    if (r.play_thresholds->empty()) out += "  no robot's best deviation changes sign in the range\n";
    for (const auto& t : *r.play_thresholds) out += threshold_line(t);
  }
  return out;
}

}  // namespace nashgrid
