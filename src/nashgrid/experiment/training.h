// One learning run: the agents of a Learner play the game in simulation for a number of
// steps or episodes, exploring as the paper's multi-player epsilon-greedy rule says, while
// the run records the paper's metrics (Sec. VI: path length per episode, the average Q over
// iterations, convergence of the start-state stage equilibrium) and can be checkpointed and
// resumed bit for bit.
#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "nashgrid/analysis/best_response.h"
#include "nashgrid/core/random.h"
#include "nashgrid/game/stochastic_game.h"
#include "nashgrid/learning/learner.h"

namespace nashgrid {

// What a run is compared with: the exact Nash Q-table of the analysis at the start state.
struct ExactReference {
  std::vector<double> start_q;  // [joint * n + player] at game.start_state()
  // The learned start-state stage policy counts as "one of the analysis' equilibria" when
  // its largest regret in the exact stage game (start_q) is at most
  // relative_tolerance * (max - min of start_q), i.e. it is an epsilon-Nash equilibrium of
  // the exact stage game with epsilon a fixed share of that game's payoff range. This is
  // membership in the whole set of the exact stage equilibria (isolated or not).
  double relative_tolerance = 1e-2;
  double tolerance() const;
  // A game can have several stationary equilibria with different Q tables (hu-wellman-gg1
  // and paper-2 do), and learning may settle on another one than value iteration under the
  // same rule. These are the other distinct start-state tables that Nash value iteration
  // reaches under the other selection rules (first:K for every label K, welfare, maxmin,
  // own:P); the "nearest" metrics compare with all of them and start_q.
  std::vector<std::vector<double>> other_start_q;
  // The rule whose fixed point start_q is: the learner's, or, when value iteration under it
  // reaches none, the first of analyze's fallback rules that does (note says so).
  std::string rule;
  std::string note;
};

// The reference from Nash value iteration (analysis/nash_value_iteration.h) with the given
// selection rule (use the learner's, so both pick equilibria alike); when value iteration
// does not converge under it, the fallback rules of `analyze` (fallback_selection_rules: at
// most two on games of more than 20,000 states) are tried in order; throws SolverError when
// none converges.
// With `other_rules`, also fills other_start_q (games of at most 200,000 states and 2 M joint actions).
ExactReference exact_reference(const StochasticGame& game, const SelectionRule& selection,
                               double relative_tolerance = 1e-2, bool other_rules = true);

struct TrainingConfig {
  LearnerOptions learner;
  // The run stops after `steps` environment steps when steps > 0, else after `episodes`
  // episodes (an unfinished last episode of a step-limited run is not recorded).
  std::int64_t steps = 0;
  std::int64_t episodes = 0;
  // The probability that a step *exploits*: the joint action is drawn from the agents'
  // current stage policy; otherwise every robot picks uniformly among its legal actions.
  // This is the paper's epsilon (Sec. VI), the reverse of the usual epsilon-greedy one:
  // 0 = explore only, 1 = exploit only.
  double exploit_prob = 0.5;
  // The run's own seed (a batch derives it: Rng::derive_seed(base seed, seed index)).
  std::uint64_t seed = 0;
  // An episode that has not ended after this many steps is cut (truncated) and the next
  // starts from the start state, so that explore-only runs end. 0 = no limit.
  std::int64_t max_episode_steps = 10000;
  // Metrics are recorded every `metrics_every` steps (and once more at the end).
  std::int64_t metrics_every = 1000;
  // Keep the whole learned Q table in the result (for q.json).
  bool keep_tables = true;

  // Every setting that influences the run, as text (checkpoints refuse another run's file),
  // on one line. bit_exact: doubles as hex floats (what checkpoints compare);
  // otherwise as the shortest decimals that read back to the same doubles (for people).
  std::string describe(bool bit_exact = true) const;
};

struct EpisodeRecord {
  std::int64_t episode = 0;  // 0-based
  std::int64_t length = 0;   // steps until the game ended (or was cut)
  bool truncated = false;
  // The returns are kept flat beside the records (TrainingResult::returns), so that a run
  // of millions of episodes does not allocate per episode.
};

// Average Q (the paper's Fig. 8), defined exactly:
//   avg_q_start[p]   = mean over the start state's joint actions a of Q^p(s0, a);
//   avg_q_visited[p] = mean of Q^p(s, a) over every entry (s, a) updated at least once.
// For learners that keep Q^p(s, a_p) over their own actions, Q^p(s, a) means Q^p(s, a_p).
struct CheckpointRecord {
  std::int64_t step = 0;
  std::int64_t episodes = 0;  // finished so far
  std::vector<double> avg_q_start, avg_q_visited;
  std::uint64_t visited_entries = 0;
  // max over a, p of |Q^p(s0, a) - Q*^p(s0, a)|; NaN without a reference.
  double sup_norm = 0;
  // 1 / 0 when the start-state stage policy is / is not an exact stage equilibrium (see
  // ExactReference); -1 without a reference.
  int equilibrium_match = -1;
  // The same against every table of the reference (start_q and other_start_q): the smallest
  // sup-norm distance, and 1 when the policy is a stage equilibrium of any of them.
  double sup_norm_nearest = 0;
  int equilibrium_match_any = -1;
};

struct TrainingResult {
  TrainingConfig config;
  std::string algorithm;
  std::int64_t steps = 0;
  std::vector<EpisodeRecord> episodes;
  // Per episode e and player p: episode_returns[e * n + p] is the undiscounted sum of the
  // rewards, episode_discounted_returns[e * n + p] the sum of beta^t r_t (t from 0).
  std::vector<double> episode_returns, episode_discounted_returns;
  std::span<const double> returns(std::size_t e, std::size_t n) const {
    return {episode_returns.data() + e * n, n};
  }
  std::span<const double> discounted_returns(std::size_t e, std::size_t n) const {
    return {episode_discounted_returns.data() + e * n, n};
  }
  std::vector<CheckpointRecord> checkpoints;
  std::vector<double> start_q;           // learned [joint * n + p] at the start state
  std::vector<double> start_strategies;  // stage policy there, marginals player after player
  std::vector<double> start_joint_policy;
  CheckpointRecord final_metrics;
  std::optional<NashConv> nash_conv;  // of the learned stationary profile (all states)
  // The learned tables (when config.keep_tables): q[(joint_offset(s) + a) * n + p], visits.
  std::vector<double> q;
  std::vector<std::uint64_t> visits;
};

class TrainingRun {
 public:
  // `exact` may be null (no sup-norm or equilibrium match); it must outlive the run.
  TrainingRun(const StochasticGame& game, TrainingConfig config, const ExactReference* exact = nullptr);
  ~TrainingRun();
  TrainingRun(TrainingRun&&) noexcept;

  bool done() const;
  std::int64_t steps_done() const { return total_steps_; }
  // Plays at most max_steps steps (fewer when the run ends); returns how many.
  std::int64_t advance(std::int64_t max_steps);
  // The complete state of the run (learner, simulation, Rng, records) as text:
  // checkpoint_state() + history_since(0, 0).
  std::string checkpoint() const;
  // A checkpoint in two parts, so that saving often stays cheap (experiment/checkpoint_files.h):
  // the state without the records (its size does not grow with the run), and the records
  // (episodes and metric rows) from the given indices on, as a chunk to append to the
  // earlier ones.
  std::string checkpoint_state() const;
  std::string history_since(std::size_t episodes_from, std::size_t records_from) const;
  std::size_t episodes_recorded() const { return episodes_.size(); }
  std::size_t metric_records() const { return checkpoints_.size(); }
  // Restores a checkpoint (the state followed by its history chunks) of a run with the same
  // game and config; throws InputError naming `source` otherwise.
  void restore(const std::string& text, const std::string& source, std::size_t history_at = std::string::npos,
               const std::string& history_source = "");
  // Final metrics and NashConv; call once done(). Moves the records out: the run is over.
  TrainingResult finish();

  const Learner& learner() const { return *learner_; }

  // Told of every step played: the state, the joint action, which outcome of it happened
  // (index into game.transitions(s, joint)), and whether the episode ended with it (and if
  // so, whether it was cut). For recording episodes; not part of checkpoints.
  using StepObserver =
      std::function<void(StateId s, int joint, int outcome, bool episode_over, bool truncated)>;
  void observe_steps(StepObserver observer) { observer_ = std::move(observer); }

 private:
  void play_step();
  CheckpointRecord measure();
  // What a checkpoint must match to be resumed, as key=value words: every option of the run,
  // the game's sizes and discount, and hashes of its transition law (states, legal moves,
  // successors, exact probabilities) and of its rewards (exact), so a mismatch is named.
  std::vector<std::string> identity() const;

  const StochasticGame* game_;
  TrainingConfig config_;
  const ExactReference* exact_;
  std::unique_ptr<Learner> learner_;
  Rng rng_;
  StateId state_;
  std::int64_t total_steps_ = 0, episode_steps_ = 0, episodes_done_ = 0;
  double discount_power_ = 1;
  std::vector<double> returns_, discounted_;
  std::vector<EpisodeRecord> episodes_;
  std::vector<double> episode_returns_, episode_discounted_;
  std::vector<CheckpointRecord> checkpoints_;
  StepObserver observer_;
};

// Runs a whole training; `progress` (may be empty) is told the steps done now and then.
// The run's completed (not truncated) episodes: how many, and their mean length (NaN when
// there are none).
struct CompletedEpisodes {
  std::int64_t count = 0;
  double mean_length = 0;
};
CompletedEpisodes completed_episodes(const TrainingResult& r);

TrainingResult train(const StochasticGame& game, const TrainingConfig& config, const ExactReference* exact,
                     const std::function<void(std::int64_t)>& progress = {});

}  // namespace nashgrid
