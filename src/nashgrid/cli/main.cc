// nashgrid: game-theoretic multi-robot motion on grids (see README.md).
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <iostream>
#include <vector>

#include "nashgrid/cli/command.h"
#include "nashgrid/core/atomic_file.h"
#include "nashgrid/core/error.h"
#include "nashgrid/core/interrupt.h"
#include "nashgrid/core/text.h"

namespace nashgrid::cli {

namespace {
struct Entry {
  int order;
  const char* name;  // nullptr: unknown until set up
  std::function<void(CLI::App&)> setup;
};
std::vector<Entry>& registry() {
  static std::vector<Entry> r;
  return r;
}
}  // namespace

bool register_command(int order, const char* name, std::function<void(CLI::App& app)> setup) {
  registry().push_back({order, name, std::move(setup)});
  return true;
}

bool register_command(int order, std::function<void(CLI::App& app)> setup) {
  return register_command(order, nullptr, std::move(setup));
}

void emit(const std::string& text, const std::string& path) {
  if (path.empty()) {
    std::cout << text << std::flush;
  } else {
    write_file_atomically(path, text);
  }
}

}  // namespace nashgrid::cli

int main(int argc, char** argv) {
  using namespace nashgrid;
  CLI::App app{"nashgrid: Nash equilibria and multi-agent learning for robots on grids"};
  app.require_subcommand(1);
  app.set_version_flag("--version", "nashgrid 0.1.0");
  auto& entries = cli::registry();
  std::stable_sort(entries.begin(), entries.end(), [](auto& a, auto& b) { return a.order < b.order; });
  // A run that names a subcommand sets up that one alone (and those of unknown name); --help,
  // --version and mistakes see them all, so their messages are unchanged.
  const char* named = nullptr;
  if (argc > 1)
    for (const auto& e : entries)
      if (e.name != nullptr && std::strcmp(e.name, argv[1]) == 0) named = e.name;
  for (auto& e : entries)
    if (named == nullptr || e.name == nullptr || e.name == named) e.setup(app);
  int code = 0;  // a subcommand's own, when it reported its failures itself
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    if (e.get_exit_code() == 0) return app.exit(e);  // --help, --version
    // A bad command-line value: one line, like every other error; CLI11's "--jobs: ..." names
    // the field.
    std::string what = e.what();
    if (what.starts_with("-"))
      if (const auto colon = what.find(": "); colon != std::string::npos && what.find(' ') > colon)
        what = "field '" + what.substr(0, colon) + "'" + what.substr(colon);
    std::cerr << "nashgrid: error: " << escape_control(what) << " (see --help)\n";
    return 2;
  } catch (const cli::ReportedFailure& e) {
    code = e.code;
  } catch (const Interrupted& e) {
    std::cerr << "nashgrid: " << e.what() << "\n";
    return 128 + e.signal();
  } catch (const InputError& e) {
    // Input bytes in a message (an ESC sequence, a NUL, a newline) are escaped: one line, and
    // nothing from a file drives the terminal.
    std::cerr << "nashgrid: error: " << escape_control(e.what()) << "\n";
    return 2;
  } catch (const Error& e) {
    std::cerr << "nashgrid: error: " << escape_control(e.what()) << "\n";
    return 2;
  } catch (const std::bad_alloc&) {
    std::cerr << "nashgrid: error: out of memory\n";
    return 3;
  } catch (const std::exception& e) {
    std::cerr << "nashgrid: internal error: " << escape_control(e.what()) << "\n";
    return 70;
  }
  // A result that did not reach stdout (a full disk, a closed pipe, /dev/full) is not a success.
  std::cout.flush();
  if (!std::cout || std::fflush(stdout) != 0 || std::ferror(stdout)) {
    const int err = errno;
    std::cerr << "nashgrid: error: cannot write to standard output"
              << (err ? std::string(": ") + std::strerror(err) : "") << "\n";
    return 2;
  }
  return code;
}
