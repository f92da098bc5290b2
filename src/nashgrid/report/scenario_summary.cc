#include "nashgrid/report/scenario_summary.h"

#include <fmt/format.h>

#include "nashgrid/game/compile.h"
#include "nashgrid/scenario/describe.h"

namespace nashgrid {

std::string scenario_summary(const Scenario& s) {
  std::string out = fmt::format("{}: {}\n(source: {})\n\n", s.name, s.description, s.source);
  out += fmt::format("Map ({} topology, {} cells; {}):\n", to_string(s.topology.kind()),
                     s.topology.num_cells(), map_legend(s));
  out += draw_map(s) + "\n" + describe_rules(s) + "\n";
  try {
    StochasticGame g = compile(s);
    const StateId terminal = g.num_terminal_states();
    out += fmt::format(
        "Game: {} states ({} terminal, {} where play goes on), {} joint actions, {} transitions, "
        "start state ({}), about {} KiB\n",
        g.num_states(), terminal, g.num_states() - terminal, g.total_joint_actions(), g.num_transitions(),
        g.state_label(g.start_state()), (g.memory_bytes() + 1023) / 1024);
  } catch (const ModelError& e) {
    // A map too big for a tabular game is still worth seeing (imported benchmark maps).
    out += std::string("Game: not compiled: ") + e.what() + "\n";
  }
  return out;
}

}  // namespace nashgrid
