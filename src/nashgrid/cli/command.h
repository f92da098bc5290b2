// The nashgrid command is a set of subcommands, each in its own cmd_<name>.cc, each adding
// itself to the registry at start-up. Subcommands stay thin: parse, call the layers, print.
#pragma once

#include <CLI/CLI.hpp>
#include <functional>
#include <string>

#include "nashgrid/core/error.h"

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

// The value of a command-line option, parsed by a layer's function (SelectionRule::parse,
// LearningRate::parse, ...): an InputError it throws that names no file is thrown again with
// the option, as the user types it (`--selection`), as its field, so that every option's error
// names the option; the layers' own field names ("selection") are for their other callers.
template <class Parse>
auto parse_option(const std::string& option, Parse&& parse) -> decltype(parse()) {
  try {
    return parse();
  } catch (const InputError& e) {
    if (!e.where().file.empty()) throw;
    throw InputError({"", 0, 0, option}, e.what_only());
  }
}

// Writes text to stdout, or atomically to `path` when it is non-empty.
void emit(const std::string& text, const std::string& path = "");

}  // namespace nashgrid::cli
