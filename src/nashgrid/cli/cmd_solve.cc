// `nashgrid solve FILE.nfg... | FOLDER`: equilibria of strategic-form games in Gambit's .nfg
// format, printed as Gambit's "NE,p1,p2,..." lines or as JSON. Many games are solved in
// order (in parallel with --jobs), each result headed by its file name; a bad file is reported
// and the rest are still solved, and the exit code is then 2.
#include <fmt/format.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <filesystem>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <thread>

#include "nashgrid/cli/command.h"
#include "nashgrid/core/error.h"
#include "nashgrid/core/text.h"
#include "nashgrid/equilibrium/nfg_io.h"
#include "nashgrid/equilibrium/solve_methods.h"
#include "nashgrid/report/solve_output.h"

namespace nashgrid::cli {
namespace {

struct SolveArgs {
  std::vector<std::string> inputs;
  std::string method;  // empty: lh for two players, simpdiv for more
  int label = 0;
  std::string objective = "utilitarian";
  bool exact = false;
  std::string format = "text";
  int jobs = 1;
  std::size_t max_memory_mib = 0;
  double time_limit = 0;           // seconds per game for --method all; 0: none
  std::uint64_t max_vertices = 0;  // bases per game for --method all; 0: none
  long max_pivots = 0;             // pivots per game for --method simpdiv; 0: its own budget
};

// One solved game, already formatted.
struct Outcome {
  std::string file, error, text;
  SourceLocation where;            // of the error, when known
  std::string incomplete;          // why the list is incomplete (a bound of --method all was hit)
  std::vector<std::string> notes;  // for stderr
  nlohmann::json json;
};

// When --time-limit ends an enumeration started now (the epoch: no limit).
std::chrono::steady_clock::time_point deadline_of(const SolveArgs& a) {
  if (!(a.time_limit > 0)) return {};
  return std::chrono::steady_clock::now() + std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                                                std::chrono::duration<double>(a.time_limit));
}

Outcome solve_one(const std::string& file, const SolveArgs& a) {
  Outcome out;
  out.file = file;
  try {
    const NormalFormGame<Rational> g = read_nfg(file);
    SolveOptions o;
    o.method = a.method.empty() ? default_solve_method(g.num_players()) : solve_method_named(a.method);
    o.exact = a.exact;
    o.label = a.label;
    o.objective = ce_objective_named(a.objective);
    o.control.max_memory = a.max_memory_mib << 20;
    o.control.max_vertices = a.max_vertices;
    o.control.deadline = deadline_of(a);
    o.max_pivots = a.max_pivots;
    SolveResult result;
    try {
      result = solve_game(g, o, file);
    } catch (const InputError& e) {
      if (!e.where().file.empty()) throw;
      // The library names its parameter; say it as the option typed here, with the game's file.
      throw InputError(SourceLocation{file, 0, 0, "--" + e.where().field}, e.what_only());
    }
    SolveRendering r = render_solution(
        g, o.method, result, {a.exact, a.format == "json", a.time_limit, a.max_vertices, a.max_pivots});
    out.text = std::move(r.text);
    out.json = std::move(r.json);
    out.incomplete = std::move(r.incomplete);
    out.notes = std::move(r.notes);
  } catch (const InputError& e) {
    out.error = e.what();
    out.where = e.where();
    if (e.where().file.empty()) out.error = file + ": " + out.error;
  } catch (const ResourceLimitError& e) {
    out.error = file + ": " + e.what() + " (raise --max-memory)";
  } catch (const Error& e) {
    out.error = file + ": " + e.what();
  }
  out.json["file"] = file;
  return out;
}

std::vector<std::string> expand_inputs(const std::vector<std::string>& inputs) {
  std::vector<std::string> files;
  for (const auto& in : inputs) {
    std::error_code ec;
    if (std::filesystem::is_directory(in, ec)) {
      std::vector<std::string> found;
      for (const auto& entry : std::filesystem::directory_iterator(in))
        if (entry.is_regular_file() && entry.path().extension() == ".nfg")
          found.push_back(entry.path().string());
      std::sort(found.begin(), found.end());
      if (found.empty()) throw InputError(SourceLocation{in, 0, 0, ""}, "the folder has no .nfg files");
      files.insert(files.end(), found.begin(), found.end());
    } else {
      files.push_back(in);
    }
  }
  return files;
}

void run(const SolveArgs& a) {
  const auto files = expand_inputs(a.inputs);
  std::vector<Outcome> results(files.size());
  std::atomic<std::size_t> next{0};
  auto worker = [&] {
    for (std::size_t k; (k = next.fetch_add(1)) < files.size();) results[k] = solve_one(files[k], a);
  };
  const int jobs = std::max(1, std::min<int>(a.jobs, static_cast<int>(files.size())));
  std::vector<std::thread> pool;
  for (int j = 1; j < jobs; ++j) pool.emplace_back(worker);
  worker();
  for (auto& t : pool) t.join();

  // Each bad file is one line on stderr. stdout holds results only: one game's error leaves it
  // empty; with many games, a failed one's section (text) says so, and its JSON entry is
  // {"file", "error", "line", "column", "field"} (the last three when known).
  const bool many = files.size() > 1;
  std::string text;
  nlohmann::json all = nlohmann::json::array();
  int failed = 0;
  for (const auto& r : results)
    for (const auto& note : r.notes)
      std::cerr << "nashgrid: note: " << escape_control(r.file) << ": " << note << "\n";
  for (const auto& r : results) {
    if (!r.error.empty()) {
      ++failed;
      std::cerr << "nashgrid: error: " << escape_control(r.error) << "\n";
    }
    if (a.format == "json") {
      nlohmann::json j = r.json;
      if (!r.error.empty()) {
        j = {{"file", r.file}, {"error", r.error}};
        if (r.where.line > 0) j["line"] = r.where.line;
        if (r.where.column > 0) j["column"] = r.where.column;
        if (!r.where.field.empty()) j["field"] = r.where.field;
      }
      if (!many) j.erase("file");
      all.push_back(j);
    } else {
      if (many) text += "# " + r.file + "\n";
      text += r.error.empty() ? r.text : many ? "# not solved (the error is on stderr)\n" : "";
    }
  }
  if (failed > 0 && !many) throw ReportedFailure();
  if (a.format == "json") text = (many ? all.dump(2) : all[0].dump(2)) + "\n";
  emit(text);
  if (failed > 0) throw ReportedFailure();
  int incomplete = 0;
  for (const auto& r : results)
    if (!r.incomplete.empty()) {
      ++incomplete;
      std::cerr << "nashgrid: note: " << escape_control(r.file) << ": " << r.incomplete << "\n";
    }
  if (incomplete > 0) throw ReportedFailure{kExitIncomplete};
}

const bool registered = register_command(60, "solve", [](CLI::App& app) {
  auto* cmd = app.add_subcommand("solve", "Equilibria of strategic-form games in Gambit's .nfg format");
  auto a = std::make_shared<SolveArgs>();
  cmd->add_option("files", a->inputs, ".nfg files or folders of them (solved in order)")->required();
  cmd->add_option(
         "--method", a->method,
         "Two players: lh (default; Lemke-Howson from --label), all (every extreme equilibrium), "
         "support (support enumeration: every equilibrium of a nondegenerate game; a degenerate one gets a "
         "note that the list may be incomplete), pure, minimax (zero-sum on player 1's payoffs), ce, cce "
         "(joint distributions over profiles, last player's action fastest), simpdiv. Three or more "
         "players: simpdiv (default; one equilibrium by simplicial subdivision with restarts and "
         "Newton on its support, verified by regret, with a certificate: exact, or an exact bound "
         "on every player's regret), pure (every pure equilibrium, exact), support (support search "
         "in floating point, every equilibrium it finds: the list may be incomplete; --time-limit bounds "
         "it), "
         "ce, cce")
      ->check(CLI::IsMember(solve_method_names()));
  cmd->add_option("--label", a->label,
                  "Lemke-Howson's dropped label: 0..m-1 row actions, m..m+n-1 column actions");
  cmd->add_option("--objective", a->objective, "objective of ce / cce (player 1 for libertarian)")
      ->check(CLI::IsMember({"utilitarian", "egalitarian", "republican", "libertarian"}));
  cmd->add_flag("--exact", a->exact, "exact rational arithmetic; numbers printed as n/d");
  cmd->add_option("--format", a->format, "text (Gambit's NE,... lines) or json")
      ->check(CLI::IsMember({"text", "json"}));
  cmd->add_option("--jobs", a->jobs, "games solved in parallel")->check(CLI::Range(1, 256));
  cmd->add_option("--max-memory", a->max_memory_mib,
                  "MiB that --method all may hold per game (0: no limit); games of 11 or more actions per "
                  "player are enumerated by reverse search, whose memory does not grow with the vertices");
  cmd->add_option("--time-limit", a->time_limit,
                  "seconds --method all, support or simpdiv may take per game (0: no limit); when it is "
                  "reached, the equilibria found so far are printed (simpdiv: none), marked incomplete, and "
                  "the exit code is 4")
      ->check(CLI::NonNegativeNumber);
  cmd->add_option("--max-vertices", a->max_vertices,
                  "bases (vertices of the best-response polytope, with degenerate ones counted per basis) "
                  "--method all may visit per game (0: no limit); when reached, as --time-limit");
  cmd->add_option("--max-pivots", a->max_pivots,
                  "pivots --method simpdiv may make per game over all its restarts (0: its own budget of "
                  "2,000,000); when reached before an equilibrium, as --time-limit")
      ->check(CLI::NonNegativeNumber);
  cmd->callback([a] { run(*a); });
});

}  // namespace
}  // namespace nashgrid::cli
