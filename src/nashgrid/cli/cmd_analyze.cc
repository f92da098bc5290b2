// `nashgrid analyze NAME|FILE`: solves the scenario's stochastic game by Nash value
// iteration, certifies the equilibrium exactly, and prints the Nash Q table, the stage
// equilibria, the path and the values at the chosen states (text or JSON); with
// --compare-paper, our exact values beside the paper's published ones. The rendering is
// report/analysis_output.
#include <algorithm>
#include <memory>

#include "nashgrid/cli/command.h"
#include "nashgrid/cli/scenario_args.h"
#include "nashgrid/core/error.h"
#include "nashgrid/game/compile.h"
#include "nashgrid/report/analysis_output.h"

namespace nashgrid::cli {
namespace {

struct Options {
  ScenarioArgs scenario;
  std::vector<std::string> states;
  bool all_states = false;
  std::string selection = "first:0";
  bool exact = false;
  std::string format = "text";
  bool compare = false;
  std::string output;
};

const bool registered = register_command(40, "analyze", [](CLI::App& app) {
  auto* cmd =
      app.add_subcommand("analyze", "Solve a scenario exactly: Nash Q tables, certified equilibria, paths");
  auto o = std::make_shared<Options>();
  add_scenario_args(cmd, o->scenario);
  cmd->add_option("--state", o->states, "a state as the robots' cell labels, robot 1 first (8,5); repeatable")
      ->multi_option_policy(CLI::MultiOptionPolicy::TakeAll);
  cmd->add_flag("--all-states", o->all_states, "show every non-terminal state");
  cmd->add_option("--selection", o->selection,
                  "stage-equilibrium selection rule: first[:K], welfare, maxmin, own:P, random:SEED")
      ->capture_default_str();
  cmd->add_flag("--exact", o->exact, "JSON numbers as exact \"n/d\" strings, each with a _decimal copy");
  cmd->add_option("--format", o->format, "text or json")
      ->check(CLI::IsMember({"text", "json"}))
      ->capture_default_str();
  cmd->add_flag("--compare-paper", o->compare,
                "show the paper's published values beside ours (paper-1, paper-2)");
  cmd->add_option("-o,--output", o->output, "write to this file (atomically) instead of stdout");
  cmd->callback([o] {
    SelectionRule rule = SelectionRule::parse(o->selection);
    StochasticGame g = compile_from_args(o->scenario);
    NashValueIterationOptions vo;
    vo.selection = rule;
    NashValueIterationResult vi = nash_value_iteration(g, vo);
    Certificate cert = certify(g, vi.policy);
    AnalysisReport a;
    a.scenario = o->scenario.scenario;
    a.game = &g;
    a.vi = &vi;
    a.cert = &cert;
    a.selection = rule.name();
    a.nc = nash_conv(g, to_double(g, cert.policy));
    if (o->all_states) {
      for (StateId s = 0; s < g.num_states(); ++s)
        if (!g.is_terminal(s)) a.states.push_back(s);
    }
    for (const auto& label : o->states) {
      auto s = g.find_state_by_label(label);
      if (!s)
        throw InputError({"--state", 0, 0, label}, "no such state in " + o->scenario.scenario +
                                                       " (write the robots' cell labels, robot 1 first)");
      if (std::find(a.states.begin(), a.states.end(), *s) == a.states.end()) a.states.push_back(*s);
    }
    if (a.states.empty()) a.states.push_back(g.start_state());
    // Every selection rule costs a full solve and certificate: only for games of moderate size.
    if (g.num_states() <= 200000) a.found = find_equilibria(g, default_selection_rules(g));
    if (o->compare)
      a.comparisons = compare_with_paper(o->scenario.scenario, parse_overrides(o->scenario.sets), g, cert);
    emit(o->format == "json" ? analysis_json(a, o->exact) : analysis_text(a), o->output);
  });
});

}  // namespace
}  // namespace nashgrid::cli
