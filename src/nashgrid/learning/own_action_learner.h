// The common part of the learners whose agents keep Q^i(s, a_i) over their own actions
// only and ignore the others' choices (independent Q-learning, Tan 1993; WoLF-PHC, Bowling &
// Veloso 2002): each agent runs single-agent Q-learning
//   Q^i(s,a_i) <- (1 - alpha) Q^i(s,a_i) + alpha (r^i + beta max_b Q^i(s', b)),
// with alpha from the visit count of (s, a_i) by default and terminal states worth 0.
#pragma once

#include <vector>

#include "nashgrid/learning/learner.h"

namespace nashgrid {

class OwnActionLearner : public Learner {
 public:
  double q(StateId s, int joint, int player) const override;
  bool joint_action_values() const override { return false; }
  std::uint64_t visits(StateId s, int joint) const override;
  void update(StateId s, int joint, std::span<const double> rewards, StateId next) override;
  void stage_joint_policy(StateId s, std::span<double> out) override;
  void save(StateWriter& w) const override;
  void load(StateReader& r) override;

  // Player p's own-action values in s.
  std::span<const double> own_q(StateId s, int p) const {
    std::size_t k = static_cast<std::size_t>(s) * n_ + p;
    return {q_.data() + first_[k], q_.data() + first_[k + 1]};
  }

 protected:
  OwnActionLearner(const StochasticGame& game, const LearnerOptions& options);
  // Called after player p's entry (s, a) was updated (WoLF-PHC moves its policy here).
  virtual void after_update(StateId /*s*/, int /*p*/, int /*a*/) {}
  // First index of the highest value (the deterministic tie rule).
  static int argmax(std::span<const double> v);
  std::size_t slot(StateId s, int p) const { return first_[static_cast<std::size_t>(s) * n_ + p]; }
  std::size_t n_;
  LearnerOptions options_;
  std::vector<std::size_t> first_;  // [s * n + p] -> into q_, size S * n + 1

 private:
  double discount_;
  std::vector<double> q_;
  std::vector<std::uint64_t> visits_;
  std::vector<double> vnext_;
};

// Independent Q-learning: each agent acts greedily on its own Q (first maximum).
class IndependentQLearner : public OwnActionLearner {
 public:
  IndependentQLearner(const StochasticGame& game, const LearnerOptions& options)
      : OwnActionLearner(game, options) {}
  int exploit(StateId s, Rng& rng) override;
  void stage_strategies(StateId s, std::span<double> out) override;
};

}  // namespace nashgrid
