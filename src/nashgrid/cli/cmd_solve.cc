// `nashgrid solve FILE.nfg... | FOLDER`: equilibria of strategic-form games in Gambit's .nfg
// format, printed as Gambit's "NE,p1,p2,..." lines or as JSON. Many games are solved in
// order (in parallel with --jobs), each result headed by its file name; a bad file is reported
// and the rest are still solved, and the exit code is then 2.
#include <fmt/format.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <thread>

#include "nashgrid/cli/command.h"
#include "nashgrid/core/error.h"
#include "nashgrid/core/text.h"
#include "nashgrid/equilibrium/bimatrix.h"
#include "nashgrid/equilibrium/lemke_howson.h"
#include "nashgrid/equilibrium/linear_programs.h"
#include "nashgrid/equilibrium/nfg_io.h"
#include "nashgrid/equilibrium/nplayer_pure.h"
#include "nashgrid/equilibrium/nplayer_solver.h"
#include "nashgrid/equilibrium/nplayer_support.h"
#include "nashgrid/equilibrium/support_enumeration.h"
#include "nashgrid/equilibrium/verify.h"
#include "nashgrid/equilibrium/vertex_enumeration.h"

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
};

// One solved game, already formatted.
struct Outcome {
  std::string file, error, text;
  SourceLocation where;    // of the error, when known
  std::string incomplete;  // why the list is incomplete (a bound of --method all was hit)
  nlohmann::json json;
};

std::string num(double v) { return fmt::format("{}", v == 0 ? 0.0 : v); }
std::string num(const Rational& v) { return to_string(v); }
nlohmann::json jnum(double v) { return v == 0 ? 0.0 : v; }
nlohmann::json jnum(const Rational& v) { return to_string(v); }

// Without --exact, games read from a file (exact numbers) are still solved exactly by the
// two-player methods, and the results rounded once to the nearest double: correct to the
// last digit, unlike a floating-point solve (nearest_doubles).

template <class T>
void add_profiles(const std::vector<Equilibrium<T>>& eqs, const char* tag, Outcome& out) {
  nlohmann::json list = nlohmann::json::array();
  for (const auto& e : eqs) {
    std::string line = tag;
    nlohmann::json strategies = nlohmann::json::array();
    for (const auto& s : e.strategies) {
      nlohmann::json js = nlohmann::json::array();
      for (const auto& v : s) {
        line += "," + num(v);
        js.push_back(jnum(v));
      }
      strategies.push_back(js);
    }
    nlohmann::json payoffs = nlohmann::json::array();
    for (const auto& v : e.payoffs) payoffs.push_back(jnum(v));
    out.text += line + "\n";
    list.push_back({{"strategies", strategies}, {"payoffs", payoffs}});
  }
  out.json["equilibria"] = list;
}

// The pure equilibria, written straight from their profiles: the lines and JSON of
// add_profiles(pure_equilibria(g)) without a dense strategy vector per equilibrium (on a
// 100000 x 2 game each is 100,002 numbers: 1.3 GB and 9 s for 92 equilibria). Found by one
// pass per player (linear in the profiles).
void add_pure_profiles(const NormalFormGame<Rational>& g, bool exact, bool json, Outcome& out) {
  PureEquilibriumMarks marks;
  nlohmann::json list = nlohmann::json::array();
  for (const std::size_t k : marks.find(g)) {
    const auto a = g.profile(k);
    std::string line = "NE";
    nlohmann::json strategies = nlohmann::json::array(), payoffs = nlohmann::json::array();
    for (int p = 0; p < g.num_players(); ++p) {
      line.reserve(line.size() + 2 * static_cast<std::size_t>(g.num_actions(p)));
      nlohmann::json js = nlohmann::json::array();
      for (int b = 0; b < g.num_actions(p); ++b) {
        line += b == a[p] ? ",1" : ",0";
        if (json)
          js.push_back(exact ? nlohmann::json(b == a[p] ? "1" : "0") : nlohmann::json(b == a[p] ? 1.0 : 0.0));
      }
      if (json) {
        strategies.push_back(std::move(js));
        payoffs.push_back(exact ? jnum(g.payoff(k, p)) : jnum(nearest_double(g.payoff(k, p))));
      }
    }
    out.text += line + "\n";
    if (json) list.push_back({{"strategies", std::move(strategies)}, {"payoffs", std::move(payoffs)}});
  }
  out.json["equilibria"] = std::move(list);
}

Bimatrix<Rational> two_players(const NormalFormGame<Rational>& g, const std::string& file,
                               const std::string& method) {
  if (g.num_players() != 2)
    throw InputError(SourceLocation{file, 0, 0, "--method"},
                     "method '" + method + "' needs a two-player game; this one has " +
                         std::to_string(g.num_players()) + " players (use simpdiv, pure or support)");
  return to_bimatrix(g);
}

// An upper bound on q as a double (q's nearest double, or the next one up).
double double_above(const Rational& q) {
  double d = nearest_double(q);
  if (rational_from_double(d) < q) d = std::nextafter(d, INFINITY);
  return d;
}

// Appends what is exactly true of a profile found in doubles: an exact rational equilibrium,
// or exact bounds on every player's regret (an epsilon-equilibrium); JSON "certificate".
void add_certificate(const NormalFormGame<Rational>& g, const StrategyProfile<double>& s, bool exact_output,
                     Outcome& out) {
  const NplayerCertificate c = certify(g, s);
  nlohmann::json j;
  nlohmann::json profile = nlohmann::json::array(), bound = nlohmann::json::array();
  for (const auto& sp : c.profile) {
    nlohmann::json js = nlohmann::json::array();
    for (const auto& v : sp) js.push_back(to_string(v));
    profile.push_back(js);
  }
  if (c.exact) {
    std::string line = "# certificate: exact equilibrium NE";
    for (const auto& sp : c.profile)
      for (const auto& v : sp) line += "," + to_string(v);
    out.text += line + " (zero regret in exact arithmetic)\n";
    j = {{"kind", "exact"}, {"profile", profile}};
  } else {
    std::string line = "# certificate: epsilon-equilibrium, regret of each player at most";
    nlohmann::json bd = nlohmann::json::array();
    for (std::size_t p = 0; p < c.regret_bound.size(); ++p) {
      line += (p ? ", " : " ") + fmt::format("{:.3g}", double_above(c.regret_bound[p]));
      bound.push_back(to_string(c.regret_bound[p]));
      bd.push_back(double_above(c.regret_bound[p]));
    }
    out.text += line + " (exact, for the printed " + (exact_output ? "rationals" : "doubles as rationals") +
                " scaled to sum to 1)\n";
    j = {{"kind", "epsilon"}, {"profile", profile}, {"regret_bound", bound}, {"regret_bound_double", bd}};
  }
  out.json["certificate"] = j;
}

CeObjective objective_of(const std::string& s) {
  if (s == "utilitarian") return CeObjective::kUtilitarian;
  if (s == "egalitarian") return CeObjective::kEgalitarian;
  if (s == "republican") return CeObjective::kRepublican;
  return CeObjective::kLibertarian;
}

// When --time-limit ends an enumeration started now (the epoch: no limit).
std::chrono::steady_clock::time_point deadline_of(const SolveArgs& a) {
  if (!(a.time_limit > 0)) return {};
  return std::chrono::steady_clock::now() + std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                                                std::chrono::duration<double>(a.time_limit));
}

// With a bound given, JSON says whether the list is complete; a list cut short by one says so
// in every format (and the exit code is 4). `steps` counts what the enumeration went through.
void mark_bounded(const SolveArgs& a, bool bounded, const std::string& stopped_by, std::uint64_t steps,
                  const char* what, std::size_t found, Outcome& out) {
  if (bounded) out.json["complete"] = stopped_by.empty();
  if (stopped_by.empty()) return;
  const std::string bound = stopped_by == "--time-limit" ? fmt::format("--time-limit {}", a.time_limit)
                                                         : fmt::format("--max-vertices {}", a.max_vertices);
  out.incomplete =
      fmt::format("incomplete: stopped by {} after {} {}; the {} equilibria found are only part of the list",
                  bound, steps, what, found);
  out.text += "# " + out.incomplete + "\n";
  out.json["stopped_by"] = stopped_by;
  out.json[std::string(what) == "bases" ? "bases_visited" : "support_pairs_checked"] = steps;
}

Outcome solve_one(const std::string& file, const SolveArgs& a) {
  Outcome out;
  out.file = file;
  out.json["file"] = file;
  try {
    const NormalFormGame<Rational> g = read_nfg(file);
    const NormalFormGame<double> gd = to_double(g, file);  // refuses payoffs beyond double range
    const std::string m = !a.method.empty() ? a.method : g.num_players() == 2 ? "lh" : "simpdiv";
    const bool lp = m == "minimax" || m == "ce" || m == "cce";
    if (a.exact && lp)
      throw InputError(SourceLocation{"", 0, 0, "--exact"},
                       "method '" + m + "' is solved in floating point only (an LP solver)");
    if (m == "lh" || m == "all") {
      const auto b = two_players(g, file, m);
      if (m == "lh" && (a.label < 0 || a.label >= b.rows + b.cols))
        throw InputError(
            SourceLocation{file, 0, 0, "--label"},
            "label " + std::to_string(a.label) + " is outside 0.." + std::to_string(b.rows + b.cols - 1));
      EnumerationControl control;
      control.max_memory = a.max_memory_mib << 20;
      control.max_vertices = a.max_vertices;
      control.deadline = deadline_of(a);
      std::vector<Equilibrium<Rational>> eqs;
      std::uint64_t bases = 0;
      std::string stopped_by;
      if (m == "lh") {
        eqs = {lemke_howson(b, a.label)};
      } else {
        try {
          eqs = extreme_equilibria(b, control);
        } catch (EnumerationStopped& stop) {
          eqs = std::move(stop.found);
          bases = stop.bases;
          stopped_by = stop.reason == EnumerationStopped::kTimeLimit ? "--time-limit" : "--max-vertices";
        }
      }
      if (a.exact)
        add_profiles(eqs, "NE", out);
      else
        add_profiles(nearest_doubles(eqs), "NE", out);
      if (m == "all")
        mark_bounded(a, a.time_limit > 0 || a.max_vertices > 0, stopped_by, bases, "bases", eqs.size(), out);
    } else if (m == "support") {
      if (g.num_players() == 2) {
        const auto b = to_bimatrix(g);
        std::vector<Equilibrium<Rational>> eqs;
        std::uint64_t pairs = 0;
        std::string stopped_by;
        try {
          eqs = support_enumeration(b, deadline_of(a));
        } catch (EnumerationStopped& stop) {
          eqs = std::move(stop.found);
          pairs = stop.bases;
          stopped_by = "--time-limit";
        }
        if (a.exact)
          add_profiles(eqs, "NE", out);
        else
          add_profiles(nearest_doubles(eqs), "NE", out);
        mark_bounded(a, a.time_limit > 0, stopped_by, pairs, "pairs of supports", eqs.size(), out);
      } else {
        if (a.exact)
          throw InputError(SourceLocation{file, 0, 0, "--exact"},
                           "support search for more than two players runs in floating point only");
        SupportSearchOptions opt;
        opt.max_equilibria = 0;
        add_profiles(support_search_equilibria(gd, opt), "NE", out);
        // The search solves each support's polynomial system numerically from a few starts:
        // it can miss equilibria (Gambit's 2x2x2.nfg has 9; it finds 8).
        std::cerr << "nashgrid: note: " << file
                  << ": the support search for more than two players may miss equilibria; the list may be "
                     "incomplete\n";
      }
    } else if (m == "simpdiv") {
      NplayerSolver solver;
      NplayerOptions opt;
      opt.mixed_only = true;
      const NplayerResult r = solver.solve(gd, opt);
      if (!r.found)
        throw SolverError(
            fmt::format("simplicial subdivision found no profile within the regret tolerance "
                        "(smallest regret {:.3g} after {} restarts)",
                        r.max_regret, r.restarts));
      const NplayerCertificate c = certify(g, r.strategies);
      if (a.exact)
        add_profiles(std::vector{Equilibrium<Rational>{c.profile, expected_payoffs(g, c.profile)}}, "NE",
                     out);
      else
        add_profiles(std::vector{Equilibrium<double>{r.strategies, r.payoffs}}, "NE", out);
      add_certificate(g, r.strategies, a.exact, out);
      out.json["restarts"] = r.restarts;
      out.json["pivots"] = r.pivots;
    } else if (m == "pure") {
      add_pure_profiles(g, a.exact, a.format == "json", out);
    } else if (m == "minimax") {
      two_players(g, file, m);
      const auto z = solve_zero_sum(gd);
      Equilibrium<double> e{{z.row, z.col}, expected_payoffs(gd, StrategyProfile<double>{z.row, z.col})};
      add_profiles(std::vector{e}, "NE", out);
      out.json["value"] = z.value;
    } else {  // ce, cce
      const auto d = m == "ce" ? correlated_equilibrium(gd, objective_of(a.objective), 0)
                               : coarse_correlated_equilibrium(gd, objective_of(a.objective), 0);
      std::string line = m == "ce" ? "CE" : "CCE";
      nlohmann::json jd = nlohmann::json::array(), ju = nlohmann::json::array();
      for (double v : d) {
        line += "," + num(v);
        jd.push_back(jnum(v));
      }
      for (double v : expected_payoffs(gd, d)) ju.push_back(jnum(v));
      out.text += line + "\n";
      out.json["distributions"] = nlohmann::json::array({{{"distribution", jd}, {"payoffs", ju}}});
    }
  } catch (const InputError& e) {
    out.error = e.what();
    out.where = e.where();
    if (e.where().file.empty()) out.error = file + ": " + out.error;
  } catch (const ResourceLimitError& e) {
    out.error = file + ": " + e.what() + " (raise --max-memory)";
  } catch (const Error& e) {
    out.error = file + ": " + e.what();
  }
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
  cmd->add_option("--method", a->method,
                  "Two players: lh (default; Lemke-Howson from --label), all (every extreme equilibrium), "
                  "support (support enumeration), pure, minimax (zero-sum on player 1's payoffs), ce, cce "
                  "(joint distributions over profiles, last player's action fastest), simpdiv. Three or more "
                  "players: simpdiv (default; one equilibrium by simplicial subdivision with restarts and "
                  "Newton on its support, verified by regret, with a certificate: exact, or an exact bound "
                  "on every player's regret), pure (every pure equilibrium, exact), support (support search "
                  "in floating point, every equilibrium it finds: the list may be incomplete), ce, cce")
      ->check(CLI::IsMember({"lh", "all", "support", "pure", "minimax", "ce", "cce", "simpdiv"}));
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
                  "seconds --method all (and support on two players) may take per game (0: no limit); when "
                  "it is reached, the equilibria found so far are printed, marked incomplete, and the exit "
                  "code is 4")
      ->check(CLI::NonNegativeNumber);
  cmd->add_option("--max-vertices", a->max_vertices,
                  "bases (vertices of the best-response polytope, with degenerate ones counted per basis) "
                  "--method all may visit per game (0: no limit); when reached, as --time-limit");
  cmd->callback([a] { run(*a); });
});

}  // namespace
}  // namespace nashgrid::cli
