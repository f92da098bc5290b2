// `nashgrid analyze NAME|FILE`: solves the scenario's stochastic game by Nash value
// iteration, certifies the equilibrium exactly, and prints the Nash Q table, the stage
// equilibria, the path and the values at the chosen states (text or JSON); with
// --compare-paper, our exact values beside the paper's published ones. The rendering is
// report/analysis_output.
//
// Every run ends: each selection rule stops at a fixed point, at an oscillation of its
// selected stage equilibria, or at its sweep budget. Without --selection, when the default rule
// first:0 reaches no fixed point the other rules are tried (all on small games, two more on big
// ones) and the first certified one is analyzed, the output saying so; exit code 3 when no rule
// tried reached a fixed point (--selection RULE: when that rule did not; the output is still
// written). The multi-rule search (--search) runs by default only on small games; --selection
// RULE alone analyzes that rule only.
#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <memory>

#include "nashgrid/analysis/equilibrium_search.h"
#include "nashgrid/cli/command.h"
#include "nashgrid/cli/scenario_args.h"
#include "nashgrid/core/error.h"
#include "nashgrid/game/compile.h"
#include "nashgrid/report/analysis_output.h"
#include "nashgrid/report/analysis_run.h"

namespace nashgrid::cli {
namespace {

struct Options {
  ScenarioArgs scenario;
  std::vector<std::string> states;
  bool all_states = false;
  std::string selection = "first:0";
  bool exact = false;
  std::string format = "text";
  bool compare = false;
  std::string output;
  bool search = false, no_search = false;
  int max_iterations = 0;
  bool quiet = false;
  int threads = 0;
  std::string max_memory;
  std::string order = "auto";
};

// "12G", "512M", "3.5GiB", "1000000" (bytes) -> bytes; InputError naming --max-memory otherwise.
std::size_t parse_bytes(const std::string& text) {
  std::size_t pos = 0;
  double x = 0;
  try {
    x = std::stod(text, &pos);
  } catch (const std::exception&) {
    pos = 0;
  }
  std::string unit = text.substr(pos);
  for (auto& c : unit) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
  double scale = 0;
  if (unit.empty() || unit == "B") scale = 1;
  if (unit == "K" || unit == "KB" || unit == "KIB") scale = 1024.0;
  if (unit == "M" || unit == "MB" || unit == "MIB") scale = 1024.0 * 1024;
  if (unit == "G" || unit == "GB" || unit == "GIB") scale = 1024.0 * 1024 * 1024;
  if (unit == "T" || unit == "TB" || unit == "TIB") scale = 1024.0 * 1024 * 1024 * 1024;
  if (pos == 0 || scale == 0 || !(x > 0))
    throw InputError({"--max-memory", 0, 0, text}, "expected a size such as 12G, 512M or a number of bytes");
  return static_cast<std::size_t>(x * scale);
}

std::size_t physical_memory() {
  const long pages = sysconf(_SC_PHYS_PAGES), page = sysconf(_SC_PAGE_SIZE);
  return pages > 0 && page > 0 ? static_cast<std::size_t>(pages) * static_cast<std::size_t>(page)
                               : std::size_t{1} << 40;
}

std::string gib(std::size_t bytes) {
  char buf[32];
  const double mib = static_cast<double>(bytes) / (1024.0 * 1024);
  if (mib < 1024)
    std::snprintf(buf, sizeof buf, "%.1f MiB", mib);
  else
    std::snprintf(buf, sizeof buf, "%.2f GiB", mib / 1024);
  return buf;
}

// One line on stderr, redrawn at most 5 times a second, once the run is older than 2 s and
// only when stderr is a terminal: rule, sweep / budget, residual, states per second, elapsed.
class SweepProgress {
 public:
  SweepProgress(bool enabled, StateId states) : enabled_(enabled), states_(states) {}
  ~SweepProgress() { clear(); }
  void start_rule(const std::string& rule) {
    rule_ = rule;
    rule_start_ = Clock::now();
  }
  bool operator()(const NashValueIterationProgress& p) {
    if (!enabled_) return true;
    const auto now = Clock::now();
    if (now - start_ < std::chrono::seconds(2) || now - last_ < std::chrono::milliseconds(200)) return true;
    last_ = now;
    const double rule_secs = std::chrono::duration<double>(now - rule_start_).count();
    const double secs = std::chrono::duration<double>(now - start_).count();
    std::fprintf(
        stderr, "\r\033[Kanalyze: rule %s, sweep %d/%d, residual %.3g, %.3g states/s, %.0f s", rule_.c_str(),
        p.sweep, p.budget, p.residual,
        rule_secs > 0 ? static_cast<double>(p.sweep) * static_cast<double>(states_) / rule_secs : 0.0, secs);
    std::fflush(stderr);
    drawn_ = true;
    return true;
  }
  void clear() {
    if (drawn_) std::fputs("\r\033[K", stderr);
    drawn_ = false;
  }

 private:
  using Clock = std::chrono::steady_clock;
  bool enabled_;
  StateId states_;
  std::string rule_;
  Clock::time_point start_ = Clock::now(), last_ = start_, rule_start_ = start_;
  bool drawn_ = false;
};

const bool registered = register_command(40, "analyze", [](CLI::App& app) {
  auto* cmd =
      app.add_subcommand("analyze", "Solve a scenario exactly: Nash Q tables, certified equilibria, paths");
  auto o = std::make_shared<Options>();
  add_scenario_args(cmd, o->scenario);
  cmd->add_option("--state", o->states, "a state as the robots' cell labels, robot 1 first (8,5); repeatable")
      ->multi_option_policy(CLI::MultiOptionPolicy::TakeAll);
  cmd->add_flag("--all-states", o->all_states, "show every non-terminal state");
  auto* selection =
      cmd->add_option("--selection", o->selection,
                      "stage-equilibrium selection rule: first[:K], welfare, maxmin, own:P, random:SEED; "
                      "given alone, only this rule is analyzed (without it: first:0, and when that reaches "
                      "no fixed point the next certified rule)")
          ->capture_default_str();
  auto* search =
      cmd->add_flag("--search", o->search,
                    "also run every selection rule and list the distinct equilibria (default: only "
                    "when --selection is not given and the game has at most 20000 states)");
  cmd->add_flag("--no-search", o->no_search, "never run the multi-rule search")->excludes(search);
  cmd->add_option("--max-iterations", o->max_iterations,
                  "sweep budget of each rule (0: 2 ceil(ln(1e-13) / ln(discount)) + 1000)")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();
  cmd->add_flag("-q,--quiet", o->quiet, "no progress line on stderr");
  cmd->add_option("--threads", o->threads,
                  "worker threads of value iteration (0: all cores); same result for any")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();
  cmd->add_option(
         "--sweep-order", o->order,
         "value iteration's sweeps: levels (outwards from the terminal states, threaded), states "
         "(Gauss-Seidel in state order), auto (states up to 100 states: the built-ins stay as they were)")
      ->check(CLI::IsMember({"auto", "levels", "states"}))
      ->capture_default_str();
  cmd->add_option(
      "--max-memory", o->max_memory,
      "refuse, before solving, a game whose analysis needs more (12G, 512M; default: the machine's "
      "memory)");
  cmd->add_flag("--exact", o->exact, "JSON numbers as exact \"n/d\" strings, each with a _decimal copy");
  cmd->add_option("--format", o->format, "text or json")
      ->check(CLI::IsMember({"text", "json"}))
      ->capture_default_str();
  cmd->add_flag("--compare-paper", o->compare,
                "show the paper's published values beside ours (paper-1, paper-2)");
  cmd->add_option("-o,--output", o->output, "write to this file (atomically) instead of stdout");
  cmd->callback([o, selection] {
    SelectionRule rule = parse_option("--selection", [&] { return SelectionRule::parse(o->selection); });
    const std::size_t limit = o->max_memory.empty() ? physical_memory() : parse_bytes(o->max_memory);
    // compile's own limit on its tables (2 GiB) gives way to the memory the analysis may use:
    // the whole run's estimate (game, value iteration, certificate) is checked against it below.
    CompileLimits compile_limits;
    compile_limits.max_bytes = std::max(compile_limits.max_bytes, limit);
    StochasticGame g = compile(load_from_args(o->scenario), compile_limits);
    SweepProgress progress(!o->quiet && isatty(STDERR_FILENO) == 1, g.num_states());
    NashValueIterationOptions vo;
    vo.selection = rule;
    vo.max_iterations = o->max_iterations;
    vo.threads = o->threads;
    vo.order = o->order == "levels"   ? NashValueIterationOptions::Order::kLevels
               : o->order == "states" ? NashValueIterationOptions::Order::kStates
                                      : NashValueIterationOptions::Order::kAuto;
    vo.keep_q = false;  // the output's tables come from the exact values
    {
      // Value iteration, then the exact certificate (values and the policy in rationals, the
      // evaluation's chain): estimated before anything is allocated.
      const std::size_t need = g.memory_bytes() + nash_value_iteration_memory(g, vo) + certificate_memory(g);
      if (need > limit)
        throw InputError(
            {"--max-memory", 0, 0, o->max_memory.empty() ? "(the machine's memory)" : o->max_memory},
            "analyzing " + o->scenario.scenario + " needs about " + gib(need) + " (" +
                std::to_string(g.num_states()) + " states: game " + gib(g.memory_bytes()) +
                ", value iteration " + gib(nash_value_iteration_memory(g, vo)) + ", exact certificate " +
                gib(certificate_memory(g)) + "), more than " + gib(limit));
    }
    vo.on_sweep = [&progress](const NashValueIterationProgress& p) { return progress(p); };
    AnalysisRequest request;
    request.scenario = o->scenario.scenario;
    request.rule = rule;
    request.rule_given = selection->count() > 0;
    if (o->search) request.search = true;
    if (o->no_search) request.search = false;
    request.state_labels = o->states;
    request.all_states = o->all_states;
    request.options = vo;
    request.threads = o->threads;
    request.before_rule = [&progress](const SelectionRule& r) { progress.start_rule(r.name()); };
    AnalysisRun run = run_analysis(g, request);
    AnalysisReport& a = run.report;
    const NashValueIterationResult& vi = run.vi();
    const SelectionRule& analyzed = run.analyzed->chosen().rule;
    progress.clear();
    if (o->compare)
      a.comparisons = compare_with_paper(o->scenario.scenario, parse_overrides(o->scenario.sets), g, *a.cert);
    emit(o->format == "json" ? analysis_json(a, o->exact) : analysis_text(a), o->output);
    // The analyzed rule found no fixed point: the output says how; the exit code says so too.
    // (Searched rules without one are listed in the output, each with how it ended.)
    if (!vi.converged) {
      std::cerr << "nashgrid: analyze: rule " << rule.name() << ": " << vi.describe(g) << "\n";
      if (!a.fallback.rule.empty()) {
        std::cerr << "nashgrid: analyze: no selection rule reached a certified fixed point (tried "
                  << rule.name();
        for (const auto& name : a.fallback.tried) std::cerr << ", " << name;
        std::cerr << "; " << a.fallback.note << ") (exit code 3); --max-iterations raises the budget\n";
      } else {
        std::cerr << "nashgrid: analyze: the selection rule reached no fixed point (exit code 3); "
                     "--max-iterations raises the budget, --selection picks another rule\n";
      }
      std::cout.flush();
      std::exit(3);
    }
    if (a.fallback.found && !o->quiet)
      std::cerr << "nashgrid: analyze: the default rule " << rule.name()
                << " reached no fixed point; analyzed " << analyzed.name() << " instead\n";
  });
});

}  // namespace
}  // namespace nashgrid::cli
