// nashgrid: game-theoretic multi-robot motion on grids (see README.md).
#include <fcntl.h>
#include <sys/resource.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <iostream>
#include <memory>
#include <vector>

#include "nashgrid/cli/command.h"
#include "nashgrid/core/atomic_file.h"
#include "nashgrid/core/distributed.h"
#ifdef NASHGRID_WITH_MPI
#include "nashgrid/core/distributed_mpi.h"
#endif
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

namespace {

using namespace nashgrid;

#ifdef NASHGRID_WITH_MPI
int error_fd = 2;  // this rank's own stderr, kept when a rank other than 0 is silenced

// A failure that may have happened on this rank alone while the others wait in a collective:
// said with the rank, then every rank ends (MPI_Abort). On one process: said as usual.
int failed(int code, const std::string& line, bool every_rank_alike) {
  if (world().size() > 1 && !every_rank_alike) {
    const std::string text = "nashgrid (rank " + std::to_string(world().rank()) + " of " +
                             std::to_string(world().size()) + "): " + line.substr(line.find(' ') + 1) + "\n";
    if (::write(error_fd, text.data(), text.size()) < 0) {
    }
    abort_mpi(code);
  }
  std::cerr << line << "\n";
  return code;
}

// NASHGRID_MPI_STATS=1: every rank says, at its end, what it received from the others and its
// peak memory (docs/scaling.md measures with it).
void report_rank_stats() {
  if (world().size() == 1 || std::getenv("NASHGRID_MPI_STATS") == nullptr) return;
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  const std::string text = "nashgrid rank " + std::to_string(world().rank()) + " of " +
                           std::to_string(world().size()) + ": received " +
                           std::to_string(world().bytes_received()) + " bytes in collectives, peak RSS " +
                           std::to_string(u.ru_maxrss / 1024) + " MiB\n";
  if (::write(error_fd, text.data(), text.size()) < 0) {
  }
}

// Ranks other than 0 compute what rank 0 computes (or their share of it) but say nothing:
// standard output and error go to /dev/null (their files are not written: atomic_file.h).
void silence_unless_rank_0() {
  if (world().rank() == 0) return;
  std::cout.flush();
  std::fflush(stdout);
  error_fd = ::dup(2);
  const int null = ::open("/dev/null", O_WRONLY | O_CLOEXEC);
  if (null >= 0) {
    ::dup2(null, 1);
    ::dup2(null, 2);
    ::close(null);
  }
}
#else
int failed(int code, const std::string& line, bool) {
  std::cerr << line << "\n";
  return code;
}

// Started by mpirun / srun: the MPI build, nashgrid-mpi, beside this command, runs in its
// place (same process, same arguments), so that a plain run never loads the MPI libraries.
void hand_over_to_mpi_build(char** argv) {
  const int k = mpi_launch_size();
  if (k == 0) return;
  std::error_code ec;
  const auto self = std::filesystem::read_symlink("/proc/self/exe", ec);
  if (!ec) {
    const auto mpi = self.parent_path() / "nashgrid-mpi";
    ::execv(mpi.c_str(), argv);
  }
  if (k == 1) return;  // one rank: the plain command is the same run
  std::cerr << "nashgrid: error: started by an MPI launcher"
            << (k > 1 ? " with " + std::to_string(k) + " ranks" : "")
            << ", but there is no nashgrid-mpi beside this nashgrid (build with -DNASHGRID_MPI=ON and "
               "Open MPI installed); every rank would run the whole job\n";
  std::exit(2);
}
#endif

}  // namespace

int main(int argc, char** argv) {
  using namespace nashgrid;
#ifdef NASHGRID_WITH_MPI
  std::unique_ptr<Communicator> mpi;
  try {
    mpi = start_mpi(&argc, &argv);
  } catch (const Error& e) {
    std::cerr << "nashgrid: error: " << e.what() << "\n";
    return 2;
  }
  set_world(mpi.get());
  silence_unless_rank_0();
#else
  hand_over_to_mpi_build(argv);
#endif
  // The analysis shares its work over the run's ranks from this thread (one process unless
  // an MPI launcher started it).
  ScopedCommunicator ranks(world());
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
    return failed(128 + e.signal(), std::string("nashgrid: ") + e.what(), true);
  } catch (const InputError& e) {
    // Input bytes in a message (an ESC sequence, a NUL, a newline) are escaped: one line, and
    // nothing from a file drives the terminal. Every rank reads the same input: it fails alike.
    return failed(2, "nashgrid: error: " + escape_control(e.what()), true);
  } catch (const Error& e) {
    return failed(2, "nashgrid: error: " + escape_control(e.what()), false);
  } catch (const std::bad_alloc&) {
    return failed(3, "nashgrid: error: out of memory", false);
  } catch (const std::exception& e) {
    return failed(70, "nashgrid: internal error: " + escape_control(e.what()), false);
  }
#ifdef NASHGRID_WITH_MPI
  report_rank_stats();
#endif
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
