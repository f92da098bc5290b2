// Episodes as they were played, step by step, for watching them later (`nashgrid view
// --episodes`): `train` and `simulate` keep some of their episodes (--record-episodes N) and
// write them as JSON Lines, one episode a line, naming states by the robots' cell labels and
// actions by name, so a file stays readable and is checked against the scenario it is
// viewed with. Format: docs/viewer.md.
#pragma once

#include <cstdint>
#include <deque>
#include <filesystem>
#include <span>
#include <string>
#include <vector>

#include "nashgrid/game/stochastic_game.h"

namespace nashgrid {

// One step: the state, the joint action played and which of its outcomes happened (index
// into game.transitions(state, joint)).
struct EpisodeStep {
  StateId state = -1;
  int joint = -1;
  int outcome = 0;
};

struct RecordedEpisode {
  std::string source;        // who played it ("simulate seed 1", "train nash-q seed 7")
  std::int64_t episode = 0;  // its number in that run, 0-based
  StateId start = -1;
  std::vector<EpisodeStep> steps;
  bool truncated = false;       // cut at the step limit rather than ended by the game
  std::vector<double> returns;  // undiscounted, per robot
  StateId final_state(const StochasticGame& game) const;
};

class EpisodeLog {
 public:
  enum class Keep { kFirst, kLast };
  // Keeps at most `max_episodes` finished episodes: the first ones or the last ones.
  EpisodeLog(const StochasticGame& game, std::int64_t max_episodes, Keep keep, std::string source);

  // Call for every step, in order; `outcome` indexes game.transitions(s, joint).
  void step(StateId s, int joint, int outcome);
  void end_episode(bool truncated);
  // Drops the episode being played (a run that stops in the middle of one).
  void discard_current() { current_.steps.clear(), current_.returns.clear(); }

  std::int64_t recorded() const { return static_cast<std::int64_t>(kept_.size()); }
  // One JSON object per line, in the order the episodes were played.
  std::string jsonl(const std::string& scenario) const;

 private:
  const StochasticGame* game_;
  std::int64_t max_;
  Keep keep_;
  std::string source_;
  std::int64_t episode_ = 0;
  bool started_ = false;
  RecordedEpisode current_;
  std::deque<RecordedEpisode> kept_;
};

// Reads a JSON Lines file of episodes and checks every step against `game` (the state
// exists, the actions are legal there, the outcome exists and leads where the file says);
// throws InputError naming the file, line and field otherwise.
std::vector<RecordedEpisode> read_episodes(const StochasticGame& game, const std::filesystem::path& file);

}  // namespace nashgrid
