// `nashgrid sweep NAME|FILE --param NAME=FROM:TO:STEP`: solves the scenario at every value of
// one parameter (a scenario parameter such as p or q, or the discount) and reports the
// equilibrium values, the equilibrium at the listed states, and the parameter values where
// that equilibrium changes (located to 1e-9; exact where rational); and, at each listed state,
// the whole set of stage equilibria of the exact Nash Q table and where that set changes.
#include <fmt/format.h>

#include <memory>
#include <nlohmann/json.hpp>

#include "nashgrid/analysis/stationary_policy.h"
#include "nashgrid/analysis/sweep.h"
#include "nashgrid/cli/command.h"
#include "nashgrid/cli/scenario_args.h"
#include "nashgrid/core/error.h"
#include "nashgrid/game/compile.h"
#include "nashgrid/scenario/loader.h"

namespace nashgrid::cli {
namespace {

using json = nlohmann::ordered_json;

struct Options {
  ScenarioArgs scenario;
  std::string param;
  std::vector<std::string> states;
  std::string selection = "first:0";
  std::string format = "text";
  std::string output;
  std::string play;  // STATE=A1,A2: the conditions for that joint action at that state
};

struct ParamSpec {
  std::string name;
  Rational from, to, step;
};

ParamSpec parse_param(const std::string& text) {
  SourceLocation where{"--param", 0, 0, text};
  auto eq = text.find('=');
  if (eq == std::string::npos || eq == 0)
    throw InputError(where, "expected NAME=FROM:TO:STEP, e.g. p=0:1/2:1/100");
  ParamSpec ps;
  ps.name = text.substr(0, eq);
  std::string rest = text.substr(eq + 1);
  std::vector<std::string> parts;
  std::size_t start = 0;
  for (std::size_t k = 0; k <= rest.size(); ++k)
    if (k == rest.size() || rest[k] == ':') {
      parts.push_back(rest.substr(start, k - start));
      start = k + 1;
    }
  if (parts.size() != 3)
    throw InputError(where, "expected NAME=FROM:TO:STEP (three numbers separated by ':')");
  Rational* dst[3] = {&ps.from, &ps.to, &ps.step};
  const char* what[3] = {"FROM", "TO", "STEP"};
  for (int k = 0; k < 3; ++k) {
    auto q = parse_rational(parts[k]);
    if (!q)
      throw InputError(where,
                       std::string(what[k]) + " '" + parts[k] + "' is not a number (write 1/3 or 0.25)");
    *dst[k] = *q;
  }
  return ps;
}

json number_pair(const Rational& q) { return json(nearest_double(q)); }

// One set of equilibria at each listed state over runs of grid points where it stays the
// same, then where it changes.
std::string sets_text(const SweepResult& res, const std::vector<std::string>& labels,
                      const std::string& param, bool repeated) {
  std::string out;
  for (std::size_t k = 0; k < labels.size(); ++k) {
    out += "\n" +
           std::string(repeated ? "Pure stage equilibria with the state's own value as the unknown at "
                                : "Stage equilibria of the exact Nash Q table at ") +
           labels[k] + (repeated ? " (the other states' values held):\n" : " (every extreme one):\n");
    auto sup = [&](std::size_t i) -> const std::vector<std::string>& {
      return repeated ? res.points[i].repeated_supports[k] : res.points[i].stage_supports[k];
    };
    for (std::size_t i = 0; i < res.points.size();) {
      std::size_t j = i;
      while (j + 1 < res.points.size() && sup(j + 1) == sup(i)) ++j;
      std::string set;
      for (const auto& x : sup(i)) set += (set.empty() ? "" : ", ") + x;
      out += fmt::format("  {} = {}{} ({} point{}): {}\n", param, to_string(res.points[i].value),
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
  for (const auto& t : th)
    out += fmt::format("  {} = {}{}: {}\n", t.param, t.exact ? to_string(*t.exact) + " = " : "",
                       fmt::format("{:.12g}", t.value), t.change);
  return out;
}

json set_thresholds_json(const std::vector<SetThreshold>& v) {
  json st = json::array();
  for (const auto& t : v)
    st.push_back({{"param", t.param},
                  {"value", t.value},
                  {"exact", t.exact ? json(to_string(*t.exact)) : json(nullptr)},
                  {"state", t.state},
                  {"appeared", t.appeared},
                  {"vanished", t.vanished},
                  {"change", t.change}});
  return st;
}

const bool registered = register_command(41, "sweep", [](CLI::App& app) {
  auto* cmd = app.add_subcommand("sweep",
                                 "Solve a scenario over a range of one parameter and locate where the "
                                 "equilibrium changes");
  auto o = std::make_shared<Options>();
  add_scenario_args(cmd, o->scenario);
  cmd->add_option("--param", o->param,
                  "NAME=FROM:TO:STEP (exact numbers: 0:1/2:1/100); NAME is a scenario "
                  "parameter or 'discount'")
      ->required();
  cmd->add_option("--state", o->states,
                  "a state to follow, as cell labels robot 1 first (5,6); repeatable "
                  "(default: the start state)")
      ->multi_option_policy(CLI::MultiOptionPolicy::TakeAll);
  cmd->add_option("--selection", o->selection, "stage-equilibrium selection rule (see analyze)")
      ->capture_default_str();
  cmd->add_option("--play", o->play,
                  "STATE=A1,A2 (e.g. 5,4=NE,N): also hold this joint action at that state and report where "
                  "each robot's best deviation from it starts or stops paying (the paper's hand conditions)");
  cmd->add_option("--format", o->format, "text or json")
      ->check(CLI::IsMember({"text", "json"}))
      ->capture_default_str();
  cmd->add_option("-o,--output", o->output, "write to this file (atomically) instead of stdout");
  cmd->callback([o] {
    ParamSpec ps = parse_param(o->param);
    ParamOverrides base = parse_overrides(o->scenario.sets);
    if (base.count(ps.name))
      throw InputError({"--param", 0, 0, ps.name}, "'" + ps.name + "' is both swept and fixed by --set");
    Scenario first = load_scenario(o->scenario.scenario, base);
    if (ps.name != "discount") {
      auto names = parameter_names(first);
      if (std::find(names.begin(), names.end(), ps.name) == names.end()) {
        std::string known;
        for (const auto& n : names) known += (known.empty() ? "" : ", ") + n;
        throw InputError({"--param", 0, 0, ps.name},
                         "the scenario has no parameter '" + ps.name +
                             "' (it has: " + (known.empty() ? std::string("none") : known) +
                             "; 'discount' is always available)");
      }
    }
    SweepOptions so;
    so.param = ps.name;
    so.from = ps.from;
    so.to = ps.to;
    so.step = ps.step;
    so.states = o->states;
    so.selection = SelectionRule::parse(o->selection);
    const std::string scenario = o->scenario.scenario;
    auto res = sweep(
        [&](const Rational& x) {
          ParamOverrides ov = base;
          ov[ps.name] = x;
          return compile(load_scenario(scenario, ov));
        },
        so);
    std::vector<ForcedPlayThreshold> play_th;
    if (!o->play.empty()) {
      auto eq = o->play.find('=');
      if (eq == std::string::npos || eq == 0 || eq + 1 == o->play.size())
        throw InputError({"--play", 0, 0, o->play}, "expected STATE=A1,A2, e.g. 5,4=NE,N");
      std::vector<std::string> acts;
      std::string rest = o->play.substr(eq + 1);
      for (std::size_t b = 0, k = 0; k <= rest.size(); ++k)
        if (k == rest.size() || rest[k] == ',') {
          acts.push_back(rest.substr(b, k - b));
          b = k + 1;
        }
      play_th = forced_play_thresholds(
          [&](const Rational& x) {
            ParamOverrides ov = base;
            ov[ps.name] = x;
            return compile(load_scenario(scenario, ov));
          },
          so, o->play.substr(0, eq), acts);
    }
    StochasticGame g0 = compile(first);
    std::vector<std::string> labels = o->states;
    if (labels.empty()) labels.push_back(g0.state_label(g0.start_state()));
    std::string out;
    if (o->format == "json") {
      json root;
      root["scenario"] = scenario;
      root["param"] = ps.name;
      root["selection"] = so.selection.name();
      root["states"] = labels;
      json points = json::array();
      for (const auto& p : res.points) {
        json po;
        po["value"] = number_pair(p.value);
        po["value_exact"] = to_string(p.value);
        po["start_values"] = p.start_values;
        json eqs = json::array();
        for (std::size_t k = 0; k < labels.size(); ++k)
          eqs.push_back({{"state", labels[k]},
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
                      {"exact", t.exact ? json(to_string(*t.exact)) : json(nullptr)},
                      {"state", t.state},
                      {"before", t.before},
                      {"after", t.after},
                      {"change", t.change}});
      root["thresholds"] = th;
      root["stage_set_thresholds"] = set_thresholds_json(res.set_thresholds);
      root["repeated_set_thresholds"] = set_thresholds_json(res.repeated_thresholds);
      if (!o->play.empty()) {
        json pt = json::array();
        for (const auto& t : play_th)
          pt.push_back({{"param", t.param},
                        {"player", t.player + 1},
                        {"value", t.value},
                        {"exact", t.exact ? json(to_string(*t.exact)) : json(nullptr)},
                        {"change", t.change}});
        root["play"] = o->play;
        root["play_thresholds"] = pt;
      }
      out = root.dump(2) + "\n";
    } else {
      out = fmt::format("{}: sweep of {} from {} to {} step {} ({} points), selection rule {}\n", scenario,
                        ps.name, to_string(ps.from), to_string(ps.to), to_string(ps.step), res.points.size(),
                        so.selection.name());
      out += fmt::format("\n  {:>12}  {:<24}", ps.name, "start values");
      for (const auto& l : labels) out += fmt::format("  equilibrium at {:<16}", l);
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
      for (const auto& t : res.thresholds)
        out += fmt::format("  {} = {}{}: {}\n", t.param, t.exact ? to_string(*t.exact) + " = " : "",
                           fmt::format("{:.12g}", t.value), t.change);
      out += sets_text(res, labels, ps.name, false);
      out += sets_text(res, labels, ps.name, true);
      if (!o->play.empty()) {
        out += "\nConditions for " + o->play + " (that play held fixed, the rest as solved):\n";
        if (play_th.empty()) out += "  no robot's best deviation changes sign in the range\n";
        for (const auto& t : play_th)
          out += fmt::format("  {} = {}{}: {}\n", t.param, t.exact ? to_string(*t.exact) + " = " : "",
                             fmt::format("{:.12g}", t.value), t.change);
      }
    }
    emit(out, o->output);
  });
});

}  // namespace
}  // namespace nashgrid::cli
