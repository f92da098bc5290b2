#include "nashgrid/game/environment.h"

#include "nashgrid/core/error.h"

namespace nashgrid {

const Transition& sample_transition(const StochasticGame& game, StateId s, int joint, Rng& rng) {
  auto ts = game.transitions(s, joint);
  if (ts.size() == 1) return ts[0];  // deterministic: no draw, so the stream is not consumed
  double u = rng.uniform01();
  for (std::size_t i = 0; i + 1 < ts.size(); ++i) {
    double p = game.outcome_kind(ts[i].kind).prob;
    if (u < p) return ts[i];
    u -= p;
  }
  return ts.back();
}

Environment::Environment(const StochasticGame& game, std::int64_t max_steps)
    : game_(&game), max_steps_(max_steps), state_(game.start_state()), rewards_(game.num_players(), 0.0) {}

StateId Environment::reset(std::uint64_t seed) {
  rng_.reseed(seed);
  return restart();
}

StateId Environment::restart() {
  state_ = game_->start_state();
  steps_ = 0;
  return state_;
}

StepResult Environment::step(int joint) {
  if (game_->is_terminal(state_)) throw ModelError("step() called on a finished episode; call reset()");
  if (joint < 0 || joint >= game_->num_joint_actions(state_))
    throw ModelError("step(): joint action " + std::to_string(joint) + " is not legal in state " +
                     game_->state_label(state_));
  const Transition& t = sample_transition(*game_, state_, joint, rng_);
  const int outcome = static_cast<int>(&t - game_->transitions(state_, joint).data());
  const OutcomeKind& k = game_->outcome_kind(t.kind);
  for (int p = 0; p < game_->num_players(); ++p) rewards_[p] = k.reward[p];
  state_ = t.next;
  ++steps_;
  bool terminated = game_->is_terminal(state_);
  bool truncated = !terminated && max_steps_ > 0 && steps_ >= max_steps_;
  return {state_, rewards_, terminated, truncated, outcome};
}

}  // namespace nashgrid
