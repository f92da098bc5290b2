// WoLF-PHC (Bowling & Veloso 2002, "Multiagent learning using a variable learning rate",
// Artificial Intelligence 136, Table 2): each agent Q-learns over its own actions and moves
// its mixed policy pi(s) towards its greedy action by delta, learning fast when losing
// (delta_lose, its current policy worse than its average policy against its own Q) and slow
// when winning (delta_win). Acting draws from pi(s).
#pragma once

#include "nashgrid/learning/own_action_learner.h"

namespace nashgrid {

class WolfPhcLearner : public OwnActionLearner {
 public:
  WolfPhcLearner(const StochasticGame& game, const LearnerOptions& options);
  int exploit(StateId s, Rng& rng) override;
  void stage_strategies(StateId s, std::span<double> out) override;
  void save(StateWriter& w) const override;
  void load(StateReader& r) override;

 protected:
  void after_update(StateId s, int p, int a) override;

 private:
  std::vector<double> pi_, avg_pi_;    // same slots as the Q table
  std::vector<std::uint64_t> counts_;  // C(s) per (s, player)
};

}  // namespace nashgrid
