// `nashgrid simulate NAME|FILE`: random play (each robot picks uniformly among its legal
// moves) for a number of seeded episodes; the mean and distribution of episode length.
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <memory>

#include "nashgrid/cli/command.h"
#include "nashgrid/cli/scenario_args.h"
#include "nashgrid/core/atomic_file.h"
#include "nashgrid/core/random.h"
#include "nashgrid/experiment/episode_log.h"
#include "nashgrid/game/environment.h"

namespace nashgrid::cli {
namespace {

struct SimulateArgs {
  ScenarioArgs scenario;
  std::int64_t episodes = 1000;
  std::uint64_t seed = 1;
  std::int64_t max_steps = 10000;
  std::int64_t record = 0;
  std::string record_file = "episodes.jsonl";
};

// Histogram buckets: 1, 2, ..., 10, then 11-20, 21-50, 51-100, 101-200, 201-500, ...
std::pair<std::int64_t, std::int64_t> bucket(std::int64_t len) {
  if (len <= 10) return {len, len};
  std::int64_t lo = 10, hi = 20;
  for (int k = 0; len > hi; ++k) {
    lo = hi;
    hi = (k % 3 == 0) ? hi / 2 * 5 : hi * 2;  // 20 -> 50 -> 100 -> 200 -> 500 -> ...
  }
  return {lo + 1, hi};
}

const bool registered = register_command(40, "simulate", [](CLI::App& app) {
  auto* cmd = app.add_subcommand("simulate", "Play random episodes and report episode lengths");
  auto a = std::make_shared<SimulateArgs>();
  add_scenario_args(cmd, a->scenario);
  cmd->add_option("--episodes", a->episodes, "number of episodes (default 1000)")
      ->check(CLI::Range(1, 100000000));
  cmd->add_option("--seed", a->seed, "random seed; the same seed gives the same episodes (default 1)");
  cmd->add_option("--max-steps", a->max_steps, "cut an episode after this many steps (default 10000)")
      ->check(CLI::Range(1, 1000000000));
  cmd->add_option("--record-episodes", a->record,
                  "write the first N episodes, step by step, as JSON Lines (for nashgrid view --episodes)")
      ->check(CLI::Range(0, 100000000));
  cmd->add_option("--record-file", a->record_file, "where --record-episodes writes (atomically)")
      ->capture_default_str();
  cmd->callback([a] {
    StochasticGame g = compile_from_args(a->scenario);
    Environment env(g, a->max_steps);
    const int n = g.num_players();
    std::vector<std::int64_t> lengths;
    std::vector<double> returns(n, 0.0);
    std::int64_t truncated = 0;
    EpisodeLog log(g, a->record, EpisodeLog::Keep::kFirst, fmt::format("simulate seed {}", a->seed));
    for (std::int64_t e = 0; e < a->episodes; ++e) {
      StateId s = env.reset(Rng::derive_seed(a->seed, static_cast<std::uint64_t>(e)));
      for (;;) {
        std::vector<int> local(n);
        for (int p = 0; p < n; ++p)
          local[p] = static_cast<int>(env.rng().uniform_int(static_cast<std::uint64_t>(g.num_actions(s, p))));
        const int joint = g.joint_index(s, local);
        StepResult r = env.step(joint);
        if (e < a->record) log.step(s, joint, r.outcome);
        for (int p = 0; p < n; ++p) returns[p] += r.rewards[p];
        s = r.next;
        if (r.terminated || r.truncated) {
          truncated += r.truncated ? 1 : 0;
          if (e < a->record) log.end_episode(r.truncated);
          break;
        }
      }
      lengths.push_back(env.steps());
    }
    double mean = 0, var = 0;
    for (auto l : lengths) mean += static_cast<double>(l);
    mean /= static_cast<double>(lengths.size());
    for (auto l : lengths) var += (static_cast<double>(l) - mean) * (static_cast<double>(l) - mean);
    double sd = lengths.size() > 1 ? std::sqrt(var / static_cast<double>(lengths.size() - 1)) : 0.0;
    std::vector<std::int64_t> sorted = lengths;
    std::sort(sorted.begin(), sorted.end());
    auto quantile = [&](double q) {
      return sorted[static_cast<std::size_t>(q * static_cast<double>(sorted.size() - 1))];
    };
    std::string out =
        fmt::format("{} random episodes of {} (seed {}, uniform legal moves, at most {} steps)\n",
                    a->episodes, a->scenario.scenario, a->seed, a->max_steps);
    out += fmt::format(
        "episode length: mean {:.3f}, sd {:.3f}, min {}, median {}, 90% {}, max {}; {} cut at the limit\n",
        mean, sd, sorted.front(), quantile(0.5), quantile(0.9), sorted.back(), truncated);
    out += "mean return (undiscounted):";
    for (int p = 0; p < n; ++p)
      out += fmt::format(" {} {:.3f}", g.player_names()[p], returns[p] / static_cast<double>(a->episodes));
    out += "\nlength distribution:\n";
    std::vector<std::pair<std::pair<std::int64_t, std::int64_t>, std::int64_t>> hist;
    for (auto l : sorted) {
      auto b = bucket(l);
      if (hist.empty() || hist.back().first != b)
        hist.push_back({b, 1});
      else
        ++hist.back().second;
    }
    for (const auto& [b, count] : hist) {
      double share = static_cast<double>(count) / static_cast<double>(a->episodes);
      std::string range =
          b.first == b.second ? std::to_string(b.first) : fmt::format("{}-{}", b.first, b.second);
      out += fmt::format("  {:>11} {:>9} {:6.2f}% {}\n", range, count, 100 * share,
                         std::string(static_cast<std::size_t>(std::lround(share * 50)), '#'));
    }
    if (a->record > 0) {
      write_file_atomically(a->record_file, log.jsonl(a->scenario.scenario));
      out += fmt::format("{} episodes recorded in {}\n", log.recorded(), a->record_file);
    }
    emit(out);
  });
});

}  // namespace
}  // namespace nashgrid::cli
