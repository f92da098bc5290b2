// `nashgrid reproduce`: the whole paper (Camuffo & Gorghetto) recomputed on the built-in
// scenarios — Tables 1-4 exactly, the Sec. V-B thresholds, Fig. 7 and Fig. 8 from Nash-Q, the
// convergence to Table 1's equilibria, and the future work it lists — into one self-contained
// HTML page with every number beside the published one, plus the CSV/JSON and figures.
#pragma once

#include <cstdint>
#include <filesystem>
#include <iosfwd>
#include <string>

namespace nashgrid {

struct ReproductionOptions {
  std::filesystem::path out_dir = "reproduction";
  bool quick = false;  // a few seeds and fewer steps: under a minute on two cores
  int jobs = 1;        // worker threads for the learning runs; results do not depend on it
  int seeds = 0;       // runs per setting; 0 = the default (quick: 3, full: 20)
  std::uint64_t seed = 2026;
  bool progress = false;     // progress bars on stderr
  std::string command_line;  // recorded in the settings section
};

struct ReproductionSummary {
  std::filesystem::path report;  // report.html
  double seconds = 0;
  int compared = 0;     // published numbers compared
  int differences = 0;  // of them, how many differ from ours
};

// Writes out_dir/report.html, out_dir/numbers.json, out_dir/data/*.csv and
// out_dir/figures/*.{png,svg}; progress lines go to `log`.
ReproductionSummary reproduce_paper(const ReproductionOptions& options, std::ostream& log);

}  // namespace nashgrid
