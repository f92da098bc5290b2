// The nashgrid command is a set of subcommands, each in its own cmd_<name>.cc, each adding
// itself to the registry at start-up. Subcommands stay thin: parse, call the layers, print.
#pragma once

#include <CLI/CLI.hpp>
#include <functional>
#include <string>

namespace nashgrid::cli {

// `setup` adds the subcommand `name` (with its options and callback) to the top-level app.
// `order` sets the order in --help. Only the subcommand a run names is set up (all of them for
// --help and errors): setting up every option of every subcommand was a third of the start-up.
bool register_command(int order, const char* name, std::function<void(CLI::App& app)> setup);
// The same for a subcommand whose name is not given: always set up.
bool register_command(int order, std::function<void(CLI::App& app)> setup);

// Thrown by a subcommand whose errors or notes are already on stderr (one line each): exit
// with `code` (2: bad input; kExitIncomplete: a bound cut a result short), nothing more.
inline constexpr int kExitIncomplete = 4;
struct ReportedFailure {
  int code = 2;
};

// Writes text to stdout, or atomically to `path` when it is non-empty.
void emit(const std::string& text, const std::string& path = "");

}  // namespace nashgrid::cli
