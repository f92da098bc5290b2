#include "nashgrid/cli/scenario_args.h"

#include "nashgrid/core/text.h"
#include "nashgrid/game/compile.h"
#include "nashgrid/scenario/expression.h"

namespace nashgrid::cli {

void add_scenario_args(CLI::App* cmd, ScenarioArgs& args) {
  cmd->add_option("scenario", args.scenario,
                  "a built-in scenario name (see `nashgrid scenarios`) or a YAML file")
      ->required();
  cmd->add_option("--set", args.sets,
                  "NAME=VALUE: override a scenario parameter with an exact value (1/3, 0.25); "
                  "'discount' sets the discount; repeatable")
      ->allow_extra_args(false)
      ->multi_option_policy(CLI::MultiOptionPolicy::TakeAll);
}

ParamOverrides parse_overrides(const std::vector<std::string>& sets) {
  ParamOverrides out;
  // Errors are placed as "--set:K:C": the K-th --set, column C of its NAME=VALUE.
  for (std::size_t k = 0; k < sets.size(); ++k) {
    const std::string& s = sets[k];
    auto eq = s.find('=');
    std::string name = eq == std::string::npos ? s : s.substr(0, eq);
    while (!name.empty() && name.back() == ' ') name.pop_back();
    while (!name.empty() && name.front() == ' ') name.erase(name.begin());
    SourceLocation where{"--set", static_cast<int>(k) + 1, 1, name.empty() ? s : name};
    if (eq == std::string::npos || name.empty())
      throw InputError(where, "expected NAME=VALUE, not '" + s + "'");
    if (out.count(name)) throw InputError(where, "'" + name + "' is set twice");
    where.column = line_column(s, eq + 1).column;
    out[name] = evaluate_expression(std::string_view(s).substr(eq + 1), {}, where);
  }
  return out;
}

Scenario load_from_args(const ScenarioArgs& args) {
  return load_scenario(args.scenario, parse_overrides(args.sets));
}

StochasticGame compile_from_args(const ScenarioArgs& args) { return compile(load_from_args(args)); }

}  // namespace nashgrid::cli
