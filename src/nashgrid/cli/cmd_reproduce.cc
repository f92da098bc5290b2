// `nashgrid reproduce`: the paper recomputed into one self-contained report (report/).
#include <unistd.h>

#include <filesystem>
#include <iostream>

#include "nashgrid/cli/command.h"
#include "nashgrid/core/interrupt.h"
#include "nashgrid/report/reproduction.h"

namespace nashgrid::cli {
namespace {

const bool registered = register_command(5, "reproduce", [](CLI::App& app) {
  auto* cmd =
      app.add_subcommand("reproduce",
                         "Recompute the whole paper (Tables 1-4, thresholds, Fig. 7-8, convergence, future "
                         "work) into one HTML report");
  auto opts = std::make_shared<ReproductionOptions>();
  auto out = std::make_shared<std::string>("reproduction");
  auto quiet = std::make_shared<bool>(false);
  cmd->add_option("--out", *out, "output folder")->capture_default_str();
  cmd->add_flag("--quick", opts->quick, "a few seeds and fewer learning steps (under a minute)");
  cmd->add_option("--jobs", opts->jobs, "worker threads (0 = one per core); results do not depend on it")
      ->capture_default_str();
  cmd->add_option("--seeds", opts->seeds, "runs per setting (default: 3 with --quick, else 20)");
  cmd->add_option("--seed", opts->seed, "base seed of every learning run")->capture_default_str();
  cmd->add_flag("--quiet", *quiet, "no progress lines");
  cmd->callback([opts, out, quiet] {
    opts->out_dir = *out;
    opts->progress = !*quiet && ::isatty(STDERR_FILENO);
    opts->command_line = "nashgrid reproduce --out " + *out + (opts->quick ? " --quick" : "") + " --jobs " +
                         std::to_string(opts->jobs) + " --seed " + std::to_string(opts->seed) +
                         (opts->seeds > 0 ? " --seeds " + std::to_string(opts->seeds) : "");
    std::ostream null_stream(nullptr);
    install_interrupt_handlers();  // Ctrl-C: stop at the next section or learning chunk (exit 130)
    ReproductionSummary summary;
    try {
      summary = reproduce_paper(*opts, *quiet ? null_stream : std::cerr);
    } catch (const Interrupted& e) {
      throw Interrupted(e.signal(),
                        std::string(e.what()) + "; " + *out +
                            "/report.html was not written by this run (the data files of the sections "
                            "that finished are in " +
                            *out + "/data)");
    }
    std::cout << "compared " << summary.compared << " published numbers, " << summary.differences
              << " differ from ours (each marked with its reason)\n"
              << "finished in " << static_cast<int>(summary.seconds + 0.5) << " s\n"
              << "report: " << std::filesystem::absolute(summary.report).string() << "\n";
  });
});

}  // namespace
}  // namespace nashgrid::cli
