// `nashgrid sweep NAME|FILE --param NAME=FROM:TO:STEP`: solves the scenario at every value of
// one parameter (a scenario parameter such as p or q, or the discount) and reports the
// equilibrium values, the equilibrium at the listed states, and the parameter values where
// that equilibrium changes (located to 1e-9; exact where rational); and, at each listed state,
// the whole set of stage equilibria of the exact Nash Q table and where that set changes.
#include <memory>
#include <utility>

#include "nashgrid/analysis/stationary_policy.h"
#include "nashgrid/analysis/sweep.h"
#include "nashgrid/cli/command.h"
#include "nashgrid/cli/scenario_args.h"
#include "nashgrid/core/error.h"
#include "nashgrid/game/compile.h"
#include "nashgrid/report/sweep_output.h"
#include "nashgrid/scenario/loader.h"

namespace nashgrid::cli {
namespace {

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

// --play STATE=A1,A2: the state and one action per robot.
std::pair<std::string, std::vector<std::string>> parse_play(const std::string& text) {
  auto eq = text.find('=');
  if (eq == std::string::npos || eq == 0 || eq + 1 == text.size())
    throw InputError({"--play", 0, 0, text}, "expected STATE=A1,A2, e.g. 5,4=NE,N");
  std::vector<std::string> acts;
  std::string rest = text.substr(eq + 1);
  for (std::size_t b = 0, k = 0; k <= rest.size(); ++k)
    if (k == rest.size() || rest[k] == ',') {
      acts.push_back(rest.substr(b, k - b));
      b = k + 1;
    }
  return {text.substr(0, eq), acts};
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
    so.selection = parse_option("--selection", [&] { return SelectionRule::parse(o->selection); });
    const std::string scenario = o->scenario.scenario;
    auto compile_at = [&](const Rational& x) {
      ParamOverrides ov = base;
      ov[ps.name] = x;
      return compile(load_scenario(scenario, ov));
    };
    auto res = sweep(compile_at, so);
    std::vector<ForcedPlayThreshold> play_th;
    if (!o->play.empty()) {
      auto [state, acts] = parse_play(o->play);
      play_th = forced_play_thresholds(compile_at, so, state, acts);
    }
    SweepReport report{scenario,  ps.name, ps.from, ps.to,   ps.step, so.selection.name(),
                       o->states, &res,    o->play, &play_th};
    if (report.states.empty()) {
      StochasticGame g0 = compile(first);
      report.states.push_back(g0.state_label(g0.start_state()));
    }
    std::string out = o->format == "json" ? sweep_json(report) : sweep_text(report);
    emit(out, o->output);
  });
});

}  // namespace
}  // namespace nashgrid::cli
