// The scenario arguments every scenario-taking subcommand shares (show, validate, simulate,
// analyze, sweep, train, ...): a positional NAME|FILE and repeatable --set NAME=VALUE.
#pragma once

#include <CLI/CLI.hpp>
#include <string>
#include <vector>

#include "nashgrid/game/stochastic_game.h"
#include "nashgrid/scenario/loader.h"
#include "nashgrid/scenario/scenario.h"

namespace nashgrid::cli {

struct ScenarioArgs {
  std::string scenario;
  std::vector<std::string> sets;
};

// Adds the positional NAME|FILE (required) and --set NAME=VALUE (repeatable) to `cmd`.
void add_scenario_args(CLI::App* cmd, ScenarioArgs& args);

// "p=1/3" -> {p: 1/3}; values are exact (integers, n/d, decimals, or expressions of numbers).
// Throws InputError naming the bad --set.
ParamOverrides parse_overrides(const std::vector<std::string>& sets);

Scenario load_from_args(const ScenarioArgs& args);
StochasticGame compile_from_args(const ScenarioArgs& args);

}  // namespace nashgrid::cli
