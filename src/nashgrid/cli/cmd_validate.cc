// `nashgrid validate NAME|FILE`: loads and compiles a scenario; any mistake is one line and
// exit code 2.
#include <fmt/format.h>

#include <memory>

#include "nashgrid/cli/command.h"
#include "nashgrid/cli/scenario_args.h"
#include "nashgrid/game/compile.h"

namespace nashgrid::cli {
namespace {

const bool registered = register_command(30, "validate", [](CLI::App& app) {
  auto* cmd = app.add_subcommand("validate", "Check a scenario file: load it, compile it, report its size");
  auto args = std::make_shared<ScenarioArgs>();
  add_scenario_args(cmd, *args);
  cmd->callback([args] {
    Scenario s = load_from_args(*args);
    StochasticGame g = compile(s);
    const StateId terminal = g.num_terminal_states();
    emit(fmt::format(
        "{}: ok: scenario '{}', {} robots, {} states ({} terminal), {} joint actions, {} transitions\n",
        args->scenario, s.name, s.num_robots(), g.num_states(), terminal, g.total_joint_actions(),
        g.num_transitions()));
  });
});

}  // namespace
}  // namespace nashgrid::cli
