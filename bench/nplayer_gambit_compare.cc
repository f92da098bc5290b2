// n-player stage games against Gambit (issue 11): the random games of nplayer_bench.cc (seed
// 11; even games uniform in [0, 1), odd games degenerate, payoffs in {0, 1}) written as .nfg
// and solved, in the same run, by
//   - NplayerSolver in process (pure pass first, as StageSolver runs it; and mixed asked for),
//   - `nashgrid solve FILE` as a process (simpdiv, the default for three or more players),
//   - Gambit's `gambit-gnm` and `gambit-simpdiv` as processes (built outside this repository).
// Per method and size: wall time per game (median, mean, p90, max), failures (no profile, a
// nonzero exit or the timeout) and returned profiles whose exact regret (certify(): the
// profile read as rationals, each player's scaled to sum to one) exceeds 1e-9, resp. 1e-6, of
// the game's payoff range. Processes are timed from fork to exit, start-up included.
// Not a Google Benchmark program (it drives external programs); run by hand:
//   bench_nplayer_gambit_compare GAMBIT_BIN_DIR NASHGRID_BINARY GAMES_PER_SIZE [TIMEOUT_S] [WORK_DIR]
// GAMBIT_BIN_DIR holds gambit-gnm and gambit-simpdiv (docs/performance.md says how we built them).
#include <fmt/format.h>
#include <sys/wait.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "nashgrid/core/random.h"
#include "nashgrid/equilibrium/nfg_io.h"
#include "nashgrid/equilibrium/nplayer_solver.h"
#include "nashgrid/equilibrium/verify.h"

namespace nashgrid {
namespace {

struct Tally {
  std::vector<double> us;
  long failures = 0, unverified9 = 0, unverified6 = 0, timeouts = 0;
  long failures_degenerate = 0;  // of the failures, on games with payoffs in {0, 1}
  double worst_regret = 0;       // relative to the payoff range, over the returned profiles
};

double range_of(const NormalFormGame<double>& g) {
  const auto [lo, hi] = std::minmax_element(g.payoffs().begin(), g.payoffs().end());
  return *hi - *lo > 0 ? *hi - *lo : 1.0;
}

void check(Tally& t, const NormalFormGame<double>& g, const NormalFormGame<Rational>& exact,
           const std::vector<std::vector<double>>& s, bool degenerate) {
  if (s.empty()) {
    ++t.failures;
    t.failures_degenerate += degenerate;
    return;
  }
  const double r = certify(exact, s).max_regret_bound.get_d() / range_of(g);
  t.worst_regret = std::max(t.worst_regret, r);
  if (r > 1e-9) ++t.unverified9;
  if (r > 1e-6) ++t.unverified6;
}

struct Run {
  std::string out;
  int status = -1;
  double us = 0;
};

Run run(const std::string& command) {
  Run r;
  const auto t0 = std::chrono::steady_clock::now();
  FILE* p = ::popen(command.c_str(), "r");
  if (!p) return r;
  char buf[4096];
  std::size_t n;
  while ((n = std::fread(buf, 1, sizeof buf, p)) > 0) r.out.append(buf, n);
  r.status = ::pclose(p);
  r.us = std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - t0).count();
  return r;
}

// The first "NE,x,y,..." line of Gambit's output (or nashgrid's text format), split per player.
std::vector<std::vector<double>> first_profile(const std::string& out, const std::vector<int>& actions) {
  std::istringstream in(out);
  std::string line;
  while (std::getline(in, line)) {
    if (line.rfind("NE,", 0) != 0) continue;
    std::vector<double> xs;
    std::istringstream f(line.substr(3));
    std::string tok;
    while (std::getline(f, tok, ',')) {
      const auto slash = tok.find('/');
      xs.push_back(slash == std::string::npos ? std::strtod(tok.c_str(), nullptr)
                                              : std::strtod(tok.substr(0, slash).c_str(), nullptr) /
                                                    std::strtod(tok.substr(slash + 1).c_str(), nullptr));
    }
    std::size_t want = 0;
    for (int a : actions) want += static_cast<std::size_t>(a);
    if (xs.size() != want) return {};
    std::vector<std::vector<double>> s;
    std::size_t k = 0;
    for (int a : actions) {
      s.emplace_back(xs.begin() + static_cast<long>(k), xs.begin() + static_cast<long>(k + a));
      k += static_cast<std::size_t>(a);
    }
    return s;
  }
  return {};
}

void print(const std::string& size, const std::string& method, Tally& t) {
  std::sort(t.us.begin(), t.us.end());
  double total = 0;
  for (double x : t.us) total += x;
  auto fmt_us = [](double us) {
    return us >= 1e6   ? fmt::format("{:.2f} s", us / 1e6)
           : us >= 1e3 ? fmt::format("{:.2f} ms", us / 1e3)
                       : fmt::format("{:.1f} us", us);
  };
  std::fputs(
      fmt::format(
          "| {} | {} | {} | {} | {} | {} | {} | {} | {} ({} degenerate, {} timeouts) | {} | {} | {:.1e} |\n",
          size, method, t.us.size(), fmt_us(t.us[t.us.size() / 2]),
          fmt_us(total / static_cast<double>(t.us.size())), fmt_us(t.us[t.us.size() * 9 / 10]),
          fmt_us(t.us.back()), fmt_us(total), t.failures, t.failures_degenerate, t.timeouts, t.unverified9,
          t.unverified6, t.worst_regret)
          .c_str(),
      stdout);
  std::fflush(stdout);
}

}  // namespace
}  // namespace nashgrid

int main(int argc, char** argv) {
  using namespace nashgrid;
  if (argc < 4) {
    std::fprintf(stderr, "usage: %s GAMBIT_BIN_DIR NASHGRID_BINARY GAMES_PER_SIZE [TIMEOUT_S] [WORK_DIR]\n",
                 argv[0]);
    return 2;
  }
  const std::string gambit = argv[1], nashgrid_bin = argv[2];
  const int count = std::atoi(argv[3]);
  const int timeout = argc > 4 ? std::atoi(argv[4]) : 20;
  const std::filesystem::path dir =
      argc > 5 ? argv[5] : std::filesystem::temp_directory_path() / "nashgrid_gambit_compare";
  std::filesystem::create_directories(dir);
  const std::string file = (dir / "game.nfg").string();
  for (const std::string tool : {"gambit-gnm", "gambit-simpdiv"})
    if (!std::filesystem::exists(gambit + "/" + tool)) {
      std::fprintf(stderr, "no %s in %s\n", tool.c_str(), gambit.c_str());
      return 2;
    }
  const std::map<std::string, std::string> commands = {
      {"nashgrid solve (process)", nashgrid_bin + " solve " + file},
      {"gambit-gnm", fmt::format("timeout {} {}/gambit-gnm -q -d 17 {}", timeout, gambit, file)},
      {"gambit-simpdiv", fmt::format("timeout {} {}/gambit-simpdiv -q -d 17 {}", timeout, gambit, file)},
  };
  std::fputs(
      "| game | method | games | median | mean | p90 | max | total | failures | regret > 1e-9 range | > 1e-6 "
      "range | worst regret / range |\n|---|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|\n",
      stdout);
  for (const std::vector<int>& actions : {std::vector<int>{4, 4, 4}, {6, 6, 6}, {4, 4, 4, 4}}) {
    std::string size;
    for (int a : actions) size += (size.empty() ? "" : "x") + std::to_string(a);
    std::map<std::string, Tally> tallies;
    Rng rng(11);
    NplayerSolver solver;
    NormalFormGame<double> g(actions);
    for (int k = 0; k < count; ++k) {
      for (double& x : g.payoffs()) x = k % 2 ? static_cast<double>(rng.uniform_int(2)) : rng.uniform01();
      const auto exact = to_rational(g);
      for (bool mixed : {false, true}) {
        NplayerOptions opt;
        opt.mixed_only = mixed;
        const auto t0 = std::chrono::steady_clock::now();
        const auto r = solver.solve(g, opt);
        const double us =
            std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - t0).count();
        Tally& t =
            tallies[mixed ? "NplayerSolver, mixed asked for (in process)" : "NplayerSolver (in process)"];
        t.us.push_back(us);
        check(t, g, exact, r.found ? r.strategies : std::vector<std::vector<double>>{}, k % 2 == 1);
      }
      { std::ofstream(file) << to_nfg(g); }
      for (const auto& [name, command] : commands) {
        const Run r = run(command + " 2>/dev/null");
        Tally& t = tallies[name];
        t.us.push_back(r.us);
        if (WIFEXITED(r.status) && WEXITSTATUS(r.status) == 124) ++t.timeouts;
        check(t, g, exact, r.status == 0 ? first_profile(r.out, actions) : std::vector<std::vector<double>>{},
              k % 2 == 1);
      }
    }
    for (auto& [name, t] : tallies) print(size, name, t);
  }
  return 0;
}
