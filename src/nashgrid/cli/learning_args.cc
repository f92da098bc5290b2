#include "nashgrid/cli/learning_args.h"

#include <cmath>
#include <cstdlib>

#include "nashgrid/cli/command.h"
#include "nashgrid/core/error.h"

namespace nashgrid::cli {

const char* const kExploitProbHelp =
    "probability of EXPLOITING at each step (the paper's epsilon, NOT the usual epsilon-greedy one): "
    "with this probability the joint action is drawn from the agents' current stage equilibrium, "
    "otherwise each robot moves uniformly at random; 0 = explore only, 1 = exploit only";

std::int64_t parse_count(const std::string& text, const std::string& field) {
  char* end = nullptr;
  double v = std::strtod(text.c_str(), &end);
  if (text.empty() || end != text.c_str() + text.size() || !(v >= 0) || v > 9e18 || std::floor(v) != v)
    throw InputError({"", 0, 0, field}, "'" + text + "' is not a whole number >= 0");
  return static_cast<std::int64_t>(v);
}

std::vector<double> parse_number_list(const std::string& text, const std::string& field) {
  std::vector<double> out;
  std::size_t start = 0;
  while (start <= text.size()) {
    std::size_t end = text.find(',', start);
    if (end == std::string::npos) end = text.size();
    std::string item = text.substr(start, end - start);
    char* stop = nullptr;
    double v = std::strtod(item.c_str(), &stop);
    if (item.empty() || stop != item.c_str() + item.size() || !std::isfinite(v))
      throw InputError({"", 0, 0, field}, "'" + item + "' in '" + text + "' is not a number");
    out.push_back(v);
    start = end + 1;
  }
  return out;
}

void add_learning_args(CLI::App* cmd, LearningArgs& a, const std::string& default_steps) {
  cmd->add_option("--algo", a.algo, "nashq | iql | friend | foe | ceq-u | ceq-e | ceq-r | ceq-l | wolf")
      ->capture_default_str();
  cmd->add_option("--steps", a.steps, "environment steps per run (1e6 allowed); default " + default_steps);
  cmd->add_option("--episodes", a.episodes, "episodes per run instead of --steps");
  cmd->add_option("--seed", a.seed, "base seed; run k uses Rng::derive_seed(seed, k)")->capture_default_str();
  cmd->add_option("--alpha", a.alpha,
                  "learning rate: visits (alpha = 1/n(s,a), Hu & Wellman), constant:A, or poly:A,W "
                  "(alpha = A / n(s,a)^W, 0.5 < W <= 1)")
      ->capture_default_str();
  cmd->add_option("--selection", a.selection,
                  "stage-equilibrium selection rule for Nash-Q: first[:K] (Lemke-Howson from label K, "
                  "default 0), welfare, maxmin, own:P, random:SEED")
      ->capture_default_str();
  cmd->add_option("--q-init", a.q_init, "initial value of every Q entry")->capture_default_str();
  cmd->add_option("--max-episode-steps", a.max_episode_steps,
                  "cut an episode after this many steps and restart from the start state (0 = never)")
      ->capture_default_str();
  cmd->add_option(
      "--metrics-every", a.metrics_every,
      "record the metrics every K steps (default: a 200th of --steps, at least 1; 1000 with --episodes)");
  cmd->add_option("--wolf-delta-win", a.wolf_delta_win, "WoLF-PHC policy step when winning")
      ->capture_default_str();
  cmd->add_option("--wolf-delta-lose", a.wolf_delta_lose, "WoLF-PHC policy step when losing")
      ->capture_default_str();
  cmd->add_option(
         "--eq-tol", a.eq_tol,
         "the learned start-state stage policy matches the analysis when its largest regret in the exact "
         "stage game is at most this share of that game's payoff range")
      ->capture_default_str();
  cmd->add_flag("--quiet", a.quiet, "no progress bar (it is drawn only when stderr is a terminal anyway)");
}

TrainingConfig training_config(const LearningArgs& a, const std::string& default_steps) {
  TrainingConfig c;
  c.learner.algorithm = parse_option("--algo", [&] { return parse_algorithm(a.algo); });
  c.learner.alpha = parse_option("--alpha", [&] { return LearningRate::parse(a.alpha); });
  c.learner.selection = parse_option("--selection", [&] { return SelectionRule::parse(a.selection); });
  c.learner.q_init = a.q_init;
  c.learner.wolf_delta_win = a.wolf_delta_win;
  c.learner.wolf_delta_lose = a.wolf_delta_lose;
  if (!(a.wolf_delta_win > 0 && a.wolf_delta_lose > 0 && a.wolf_delta_win <= 1 && a.wolf_delta_lose <= 1))
    throw InputError({"", 0, 0, "--wolf-delta-win"}, "WoLF-PHC steps must lie in (0, 1]");
  if (!a.steps.empty() && !a.episodes.empty())
    throw InputError({"", 0, 0, "--episodes"}, "give --steps or --episodes, not both");
  if (!a.episodes.empty()) {
    c.episodes = parse_count(a.episodes, "--episodes");
    if (c.episodes <= 0) throw InputError({"", 0, 0, "--episodes"}, "must be positive");
  } else {
    c.steps = parse_count(a.steps.empty() ? default_steps : a.steps, "--steps");
    if (c.steps <= 0) throw InputError({"", 0, 0, "--steps"}, "must be positive");
  }
  c.max_episode_steps = a.max_episode_steps;
  if (!a.metrics_every.empty())
    c.metrics_every = parse_count(a.metrics_every, "--metrics-every");
  else
    c.metrics_every = c.steps > 0 ? std::max<std::int64_t>(1, c.steps / 200) : 1000;
  if (c.metrics_every <= 0) throw InputError({"", 0, 0, "--metrics-every"}, "must be positive");
  if (!(a.eq_tol >= 0)) throw InputError({"", 0, 0, "--eq-tol"}, "must be >= 0");
  return c;
}

}  // namespace nashgrid::cli
