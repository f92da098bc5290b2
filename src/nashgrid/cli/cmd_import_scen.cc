// `nashgrid import-scen FILE.scen --robots K [--map FILE.map]`: a scenario file for the first K
// problems of a Moving AI .scen file (scenario/movingai.h), written to stdout or -o.
#include <filesystem>
#include <memory>

#include "nashgrid/cli/command.h"
#include "nashgrid/scenario/movingai.h"

namespace nashgrid::cli {
namespace {

struct ImportScenArgs {
  std::string scen;
  int robots = 2;
  std::string map;
  bool diagonals = false;
  std::string out;
};

const bool registered = register_command(35, "import-scen", [](CLI::App& app) {
  auto* cmd = app.add_subcommand(
      "import-scen",
      "Write a scenario for the first K start/goal pairs of a Moving AI .scen file on its .map");
  auto args = std::make_shared<ImportScenArgs>();
  cmd->add_option("scen", args->scen, "the .scen file (version 1)")->required();
  cmd->add_option("--robots,-k", args->robots, "how many problems (robots) to take, from the first line")
      ->check(CLI::Range(1, 16))
      ->capture_default_str();
  cmd->add_option("--map", args->map, "the .map file (default: the map the .scen names, beside it)");
  cmd->add_flag("--diagonals", args->diagonals, "8-connected moves (default 4-connected, as in MAPF)");
  cmd->add_option("-o,--output", args->out, "write the scenario here (atomically) instead of stdout");
  cmd->callback([args] {
    std::string out_dir = args->out.empty() ? "" : std::filesystem::path(args->out).parent_path().string();
    if (!args->out.empty() && out_dir.empty()) out_dir = ".";
    emit(import_movingai_scen(args->scen, args->robots, args->map, out_dir, args->diagonals), args->out);
  });
});

}  // namespace
}  // namespace nashgrid::cli
