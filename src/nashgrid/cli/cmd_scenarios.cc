// `nashgrid scenarios`: the built-in scenarios, one a line (--names: names only, for scripts).
#include <fmt/format.h>

#include <memory>

#include "nashgrid/cli/command.h"
#include "nashgrid/scenario/builtin.h"
#include "nashgrid/scenario/loader.h"

namespace nashgrid::cli {
namespace {

const bool registered = register_command(10, "scenarios", [](CLI::App& app) {
  auto* cmd = app.add_subcommand("scenarios", "List the built-in scenarios");
  auto names_only = std::make_shared<bool>(false);
  cmd->add_flag("--names", *names_only, "print only the names, one per line");
  cmd->callback([names_only] {
    std::string out;
    auto names = builtin_scenario_names();
    if (*names_only) {
      for (const auto& n : names) out += n + "\n";
    } else {
      std::size_t w = 4;
      for (const auto& n : names) w = std::max(w, n.size());
      out += fmt::format("{:<{}}  {:<7}  {:>6}  {}\n", "name", w, "map", "robots", "description");
      for (const auto& n : names) {
        Scenario s = load_scenario(n);
        out += fmt::format("{:<{}}  {:<7}  {:>6}  {}\n", n, w, to_string(s.topology.kind()), s.num_robots(),
                           s.description);
      }
      out += "\n`nashgrid show NAME` draws one; scenarios/*.yaml are their files.\n";
    }
    emit(out);
  });
});

}  // namespace
}  // namespace nashgrid::cli
