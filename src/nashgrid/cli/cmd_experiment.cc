// nashgrid experiment path-length|q-average|convergence|compare: the paper's Sec. VI
// experiments (Fig. 7, Fig. 8, convergence to Table 1's equilibria) and the comparison of
// algorithms its conclusion asks for. Tidy CSV from experiment/, figures from report/plot.
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <iostream>

#include "nashgrid/cli/command.h"
#include "nashgrid/cli/learning_args.h"
#include "nashgrid/cli/scenario_args.h"
#include "nashgrid/core/atomic_file.h"
#include "nashgrid/core/error.h"
#include "nashgrid/experiment/experiments.h"
#include "nashgrid/experiment/result_files.h"
#include "nashgrid/report/figures.h"
#include "nashgrid/report/plot.h"

namespace nashgrid::cli {
namespace {

struct ExperimentArgs {
  ScenarioArgs scenario;
  LearningArgs learning;
  std::string exploit_probs;
  std::string algos = "nashq,iql,friend,foe,ceq-u,ceq-e,ceq-r,ceq-l,wolf";
  int seeds = 20;
  int jobs = 1;
  double nash_conv_tol = ExperimentSettings{}.nash_conv_tolerance;
  std::string out;
};

void fill_settings(ExperimentSettings& s, const ExperimentArgs& a, const std::string& default_steps) {
  s.base = training_config(a.learning, default_steps);
  s.seeds = a.seeds;
  s.seed = a.learning.seed;
  s.jobs = a.jobs;
  s.show_progress = !a.learning.quiet && ProgressBar::stderr_is_terminal();
  s.relative_tolerance = a.learning.eq_tol;
  s.nash_conv_tolerance = a.nash_conv_tol;
  if (!(a.nash_conv_tol >= 0)) throw InputError({"", 0, 0, "--nash-conv-tol"}, "must be >= 0");
  if (a.seeds < 1) throw InputError({"", 0, 0, "--seeds"}, "need at least one seed");
  if (a.jobs < 0) throw InputError({"", 0, 0, "--jobs"}, "must be >= 0 (0 = one per core)");
}

std::filesystem::path out_dir(const ExperimentArgs& a, const std::string& kind) {
  if (!a.out.empty()) return a.out;
  std::string name = std::filesystem::path(a.scenario.scenario).stem().string();
  return std::filesystem::path("results") / (kind + "-" + name);
}

void draw(const PlotFigure& f, const std::filesystem::path& stem) {
  auto outcome = render_plot(f, stem);
  if (outcome.rendered)
    std::cout << "figure: " << outcome.files[0].string() << " and .svg\n";
  else
    std::cerr << "nashgrid: warning: " << outcome.message << "\n";
}

void path_length(const ExperimentArgs& args) {
  ExperimentArgs a = args;
  if (a.learning.steps.empty() && a.learning.episodes.empty()) a.learning.episodes = "500";
  const StochasticGame game = compile_from_args(a.scenario);
  PathLengthConfig c;
  fill_settings(c, a, "");
  if (!a.exploit_probs.empty()) c.exploit_probs = parse_number_list(a.exploit_probs, "--exploit-prob");
  auto r = run_path_length_experiment(game, c);
  auto dir = out_dir(a, "path-length");
  write_file_atomically(dir / "path_length_runs.csv", r.runs_csv);
  write_file_atomically(dir / "path_length_summary.csv", r.summary_csv);
  write_file_atomically(dir / "path_length_histogram.csv", r.histogram_csv);
  for (const auto& st : r.settings)
    std::cout << fmt::format(
        "exploit-prob {}: mean path length {:.3f} [{:.3f}, {:.3f}] over {} seeds, {} episodes "
        "({} cut), geometric fit from {} with p = {:.4f}\n",
        number_text(st.exploit_prob), st.mean.mean, st.mean.low, st.mean.high, st.run_means.size(),
        st.episodes, st.truncated, st.geometric_shift, st.geometric_p);
  draw(path_length_figure(r, a.scenario.scenario, a.learning.algo), dir / "fig7_path_length");
  draw(path_length_histogram_figure(r, a.scenario.scenario), dir / "fig7_histogram");
}

void q_average(const ExperimentArgs& a) {
  const StochasticGame game = compile_from_args(a.scenario);
  QAverageConfig c;
  fill_settings(c, a, "100000");
  if (!a.exploit_probs.empty()) c.exploit_probs = parse_number_list(a.exploit_probs, "--exploit-prob");
  auto r = run_q_average_experiment(game, c);
  auto dir = out_dir(a, "q-average");
  write_file_atomically(dir / "q_average_runs.csv", r.runs_csv);
  write_file_atomically(dir / "q_average_summary.csv", r.summary_csv);
  draw(q_average_figure(r, a.scenario.scenario, 0), dir / "fig8_q_average_start");
  draw(q_average_figure(r, a.scenario.scenario, 1), dir / "fig8_q_average_visited");
  for (const auto& curve : r.curves)
    if (!curve.steps.empty())
      std::cout << fmt::format("exploit-prob {}: average Q at the start after {} steps = {:.4f} (robot 1)\n",
                               number_text(curve.exploit_prob), curve.steps.back(),
                               curve.start[0].back().mean);
}

void write_comparison(const ComparisonResult& r, const std::filesystem::path& dir, const std::string& prefix,
                      const std::string& scenario) {
  write_file_atomically(dir / (prefix + "_runs.csv"), r.runs_csv);
  write_file_atomically(dir / (prefix + "_summary.csv"), r.summary_csv);
  write_file_atomically(dir / (prefix + "_curves.csv"), r.curves_csv);
  for (const auto& s : r.algorithms)
    std::cout << fmt::format(
        "{}: {} of {} seeds at NashConv <= {} ({:.0f}% [{:.0f}%, {:.0f}%]); {} reach the analysis' selected "
        "start-state equilibrium ({:.0f}% [{:.0f}%, {:.0f}%]), {} one of any rule's; "
        "NashConv mean {:.4g} [{:.4g}, {:.4g}], median {:.4g}, max {:.4g}; |Q - Q*|_inf mean {:.4g}\n",
        s.algorithm, s.converged, s.runs, s.nash_conv_tolerance, 100 * s.converged_share.share,
        100 * s.converged_share.low, 100 * s.converged_share.high, s.matched, 100 * s.share.share,
        100 * s.share.low, 100 * s.share.high, s.matched_any, s.nash_conv.mean, s.nash_conv.low,
        s.nash_conv.high, s.nash_conv_median, s.nash_conv_max, s.sup_norm.mean);
  for (const auto& nf : comparison_figures(r, scenario, prefix)) draw(nf.figure, dir / nf.stem);
}

void convergence(const ExperimentArgs& a) {
  const StochasticGame game = compile_from_args(a.scenario);
  ConvergenceConfig c;
  fill_settings(c, a, "100000");
  if (!a.exploit_probs.empty()) {
    auto v = parse_number_list(a.exploit_probs, "--exploit-prob");
    if (v.size() != 1) throw InputError({"", 0, 0, "--exploit-prob"}, "convergence takes one value");
    c.base.exploit_prob = v[0];
  }
  auto r = run_convergence_experiment(game, c);
  write_comparison(r, out_dir(a, "convergence"), "convergence", a.scenario.scenario);
}

void compare(const ExperimentArgs& a) {
  const StochasticGame game = compile_from_args(a.scenario);
  CompareConfig c;
  fill_settings(c, a, "100000");
  if (!a.exploit_probs.empty()) {
    auto v = parse_number_list(a.exploit_probs, "--exploit-prob");
    if (v.size() != 1) throw InputError({"", 0, 0, "--exploit-prob"}, "compare takes one value");
    c.base.exploit_prob = v[0];
  }
  c.algorithms.clear();
  std::size_t start = 0;
  while (start <= a.algos.size()) {
    std::size_t end = a.algos.find(',', start);
    if (end == std::string::npos) end = a.algos.size();
    c.algorithms.push_back(parse_algorithm(a.algos.substr(start, end - start)));
    start = end + 1;
  }
  auto r = run_compare_experiment(game, c);
  write_comparison(r, out_dir(a, "compare"), "compare", a.scenario.scenario);
}

const bool registered = register_command(61, "experiment", [](CLI::App& app) {
  auto* cmd = app.add_subcommand("experiment",
                                 "the paper's learning experiments (Sec. VI) and algorithm comparisons");
  cmd->require_subcommand(1);
  struct Kind {
    const char* name;
    const char* help;
    void (*run)(const ExperimentArgs&);
    const char* exploit_help;
  };
  static const Kind kinds[] = {
      {"path-length", "Fig. 7: mean path length per exploration setting, histogram and geometric fit",
       path_length, "comma-separated list of exploit probabilities (default 0,0.25,0.5,0.75,1)"},
      {"q-average", "Fig. 8: average Q against steps, one curve per exploration setting", q_average,
       "comma-separated list of exploit probabilities (default 0,0.5,1)"},
      {"convergence", "share of seeds reaching one of the analysis' equilibria; NashConv distribution",
       convergence, "one exploit probability (default 0.5)"},
      {"compare", "several algorithms side by side on the same metrics", compare,
       "one exploit probability (default 0.5)"},
  };
  for (const auto& k : kinds) {
    auto* sub = cmd->add_subcommand(k.name, k.help);
    auto args = std::make_shared<ExperimentArgs>();
    add_scenario_args(sub, args->scenario);
    add_learning_args(sub, args->learning, "100000 (path-length: 500 episodes)");
    sub->add_option("--exploit-prob", args->exploit_probs,
                    std::string(kExploitProbHelp) + "; " + k.exploit_help);
    sub->add_option("--seeds", args->seeds, "runs per setting")->capture_default_str();
    sub->add_option("--nash-conv-tol", args->nash_conv_tol,
                    "a run has converged when its NashConv is at most this (convergence, compare)")
        ->capture_default_str();
    sub->add_option("--jobs", args->jobs, "worker threads (0 = one per core); results do not depend on it")
        ->capture_default_str();
    sub->add_option("--out", args->out, "output folder (default results/<experiment>-<scenario>)");
    if (std::string(k.name) == "compare")
      sub->add_option("--algos", args->algos, "comma-separated algorithms")->capture_default_str();
    auto run = k.run;
    sub->callback([args, run] { run(*args); });
  }
});

}  // namespace
}  // namespace nashgrid::cli
