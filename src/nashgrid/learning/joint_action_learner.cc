#include "nashgrid/learning/joint_action_learner.h"

#include <algorithm>

namespace nashgrid {

int local_action(const StochasticGame& game, StateId s, int joint, int player) {
  int stride = 1;
  for (int p = game.num_players() - 1; p > player; --p) stride *= game.num_actions(s, p);
  return (joint / stride) % game.num_actions(s, player);
}

JointActionLearner::JointActionLearner(const StochasticGame& game, const LearnerOptions& options,
                                       PolicyLayout layout)
    : Learner(game),
      n_(static_cast<std::size_t>(game.num_players())),
      options_(options),
      layout_(layout),
      discount_(game.discount()) {
  const StateId S = game.num_states();
  q_.assign(game.total_joint_actions() * n_, options.q_init);
  visits_.assign(game.total_joint_actions(), 0);
  num_actions_.resize(static_cast<std::size_t>(S) * n_);
  values_.assign(static_cast<std::size_t>(S) * n_, 0.0);
  stale_.assign(S, 1);
  policy_first_.assign(S + 1, 0);
  for (StateId s = 0; s < S; ++s) {
    std::size_t size = 0, sum = 0;
    for (std::size_t p = 0; p < n_; ++p) {
      num_actions_[s * n_ + p] = game.num_actions(s, static_cast<int>(p));
      sum += static_cast<std::size_t>(num_actions_[s * n_ + p]);
    }
    if (!game.is_terminal(s)) {
      std::size_t joints = static_cast<std::size_t>(game.num_joint_actions(s));
      size = layout == PolicyLayout::kMarginals ? sum : layout == PolicyLayout::kJoint ? joints : joints * n_;
    }
    policy_first_[s + 1] = policy_first_[s] + size;
  }
  policy_.assign(policy_first_.back(), 0.0);
  zeros_.assign(n_, 0.0);
}

void JointActionLearner::ensure_solved(StateId s) {
  if (!stale_[s]) return;
  solve_stage(s, stage_q(s), {policy_.data() + policy_first_[s], policy_.data() + policy_first_[s + 1]},
              {values_.data() + static_cast<std::size_t>(s) * n_, n_});
  stale_[s] = 0;
}

std::span<const double> JointActionLearner::stage_values(StateId s) {
  if (game_->is_terminal(s)) return zeros_;
  ensure_solved(s);
  return {values_.data() + static_cast<std::size_t>(s) * n_, n_};
}

int JointActionLearner::exploit(StateId s, Rng& rng) {
  ensure_solved(s);
  const double* pol = policy_.data() + policy_first_[s];
  const int joints = game_->num_joint_actions(s);
  auto na = num_actions(s);
  switch (layout_) {
    case PolicyLayout::kJoint:
      return static_cast<int>(rng.sample({pol, static_cast<std::size_t>(joints)}));
    case PolicyLayout::kMarginals: {
      int joint = 0;
      for (std::size_t p = 0; p < n_; ++p) {
        int a = static_cast<int>(rng.sample({pol, static_cast<std::size_t>(na[p])}));
        joint = joint * na[p] + a;
        pol += na[p];
      }
      return joint;
    }
    case PolicyLayout::kJointPerPlayer: {
      // Each agent follows the correlated distribution it computed itself: it draws a joint
      // action from it and plays its own part, independently of the others.
      int joint = 0;
      for (std::size_t p = 0; p < n_; ++p) {
        int drawn = static_cast<int>(rng.sample({pol + p * joints, static_cast<std::size_t>(joints)}));
        joint = joint * na[p] + local_action(*game_, s, drawn, static_cast<int>(p));
      }
      return joint;
    }
  }
  return 0;
}

void JointActionLearner::update(StateId s, int joint, std::span<const double> rewards, StateId next) {
  // V(next) is taken before Q(s) changes, also when next == s: the target uses Q_t.
  std::span<const double> v = stage_values(next);
  const std::size_t g = game_->joint_offset(s) + static_cast<std::size_t>(joint);
  const double alpha = options_.alpha(++visits_[g]);
  double* q = q_.data() + g * n_;
  bool changed = false;
  for (std::size_t j = 0; j < n_; ++j) {
    const double updated = (1 - alpha) * q[j] + alpha * (rewards[j] + discount_ * v[j]);
    changed |= updated != q[j];
    q[j] = updated;
  }
  // An update that leaves Q(s) as it was keeps its stage solution (a pure function of Q(s)).
  if (changed) stale_[s] = 1;
}

void JointActionLearner::stage_strategies(StateId s, std::span<double> out) {
  ensure_solved(s);
  const double* pol = policy_.data() + policy_first_[s];
  auto na = num_actions(s);
  const int joints = game_->num_joint_actions(s);
  if (layout_ == PolicyLayout::kMarginals) {
    std::copy(pol, pol + (policy_first_[s + 1] - policy_first_[s]), out.begin());
    return;
  }
  std::fill(out.begin(), out.end(), 0.0);
  std::size_t first = 0;
  for (std::size_t p = 0; p < n_; ++p) {
    const double* dist = layout_ == PolicyLayout::kJoint ? pol : pol + p * joints;
    for (int a = 0; a < joints; ++a) out[first + local_action(*game_, s, a, static_cast<int>(p))] += dist[a];
    first += na[p];
  }
}

void JointActionLearner::stage_joint_policy(StateId s, std::span<double> out) {
  ensure_solved(s);
  const int joints = game_->num_joint_actions(s);
  if (layout_ == PolicyLayout::kJoint) {
    const double* pol = policy_.data() + policy_first_[s];
    std::copy(pol, pol + joints, out.begin());
    return;
  }
  std::size_t sum = 0;
  auto na = num_actions(s);
  for (std::size_t p = 0; p < n_; ++p) sum += na[p];
  std::vector<double> marg(sum);
  stage_strategies(s, marg);
  for (int a = 0; a < joints; ++a) {
    double pr = 1;
    std::size_t first = 0;
    for (std::size_t p = 0; p < n_; ++p) {
      pr *= marg[first + local_action(*game_, s, a, static_cast<int>(p))];
      first += na[p];
    }
    out[a] = pr;
  }
}

void JointActionLearner::save(StateWriter& w) const {
  w.tag("joint_q");
  w.f64s(q_);
  w.tag("joint_visits");
  w.u64s(visits_);
}

void JointActionLearner::load(StateReader& r) {
  r.tag("joint_q");
  r.finite_f64s(q_, "joint_q");
  r.tag("joint_visits");
  r.u64s(visits_);
  // The stage solutions are a pure function of Q(s): recomputed on demand they are the same.
  std::fill(stale_.begin(), stale_.end(), 1);
}

}  // namespace nashgrid
