// `nashgrid show NAME|FILE`: the map with cell labels, starts and goals, the rules in words,
// and the size of the compiled game (report/scenario_summary.h).
#include <memory>

#include "nashgrid/cli/command.h"
#include "nashgrid/cli/scenario_args.h"
#include "nashgrid/report/scenario_summary.h"

namespace nashgrid::cli {
namespace {

const bool registered = register_command(20, "show", [](CLI::App& app) {
  auto* cmd = app.add_subcommand("show", "Draw a scenario's map and state its rules and game size");
  auto args = std::make_shared<ScenarioArgs>();
  add_scenario_args(cmd, *args);
  cmd->callback([args] { emit(scenario_summary(load_from_args(*args))); });
});

}  // namespace
}  // namespace nashgrid::cli
