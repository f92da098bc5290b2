#include "nashgrid/learning/own_action_learner.h"

#include <algorithm>

#include "nashgrid/learning/joint_action_learner.h"

namespace nashgrid {

OwnActionLearner::OwnActionLearner(const StochasticGame& game, const LearnerOptions& options)
    : Learner(game),
      n_(static_cast<std::size_t>(game.num_players())),
      options_(options),
      discount_(game.discount()) {
  const StateId S = game.num_states();
  first_.assign(static_cast<std::size_t>(S) * n_ + 1, 0);
  for (StateId s = 0; s < S; ++s)
    for (std::size_t p = 0; p < n_; ++p) {
      std::size_t k = s * n_ + p;
      first_[k + 1] = first_[k] + static_cast<std::size_t>(game.num_actions(s, static_cast<int>(p)));
    }
  q_.assign(first_.back(), options.q_init);
  visits_.assign(first_.back(), 0);
  vnext_.assign(n_, 0.0);
}

int OwnActionLearner::argmax(std::span<const double> v) {
  int best = 0;
  for (std::size_t a = 1; a < v.size(); ++a)
    if (v[a] > v[best]) best = static_cast<int>(a);
  return best;
}

double OwnActionLearner::q(StateId s, int joint, int player) const {
  return q_[slot(s, player) + local_action(*game_, s, joint, player)];
}

std::uint64_t OwnActionLearner::visits(StateId s, int joint) const {
  std::uint64_t m = ~std::uint64_t{0};
  for (std::size_t p = 0; p < n_; ++p) {
    int ip = static_cast<int>(p);
    m = std::min(m, visits_[slot(s, ip) + local_action(*game_, s, joint, ip)]);
  }
  return m;
}

void OwnActionLearner::update(StateId s, int joint, std::span<const double> rewards, StateId next) {
  const bool end = game_->is_terminal(next);
  // Each agent's update, in player order; V(next) is read before any entry of s changes.
  std::vector<double>& vnext = vnext_;
  std::fill(vnext.begin(), vnext.end(), 0.0);
  if (!end)
    for (std::size_t p = 0; p < n_; ++p) {
      auto own = own_q(next, static_cast<int>(p));
      vnext[p] = *std::max_element(own.begin(), own.end());
    }
  for (std::size_t p = 0; p < n_; ++p) {
    int ip = static_cast<int>(p);
    int a = local_action(*game_, s, joint, ip);
    std::size_t k = slot(s, ip) + static_cast<std::size_t>(a);
    double alpha = options_.alpha(++visits_[k]);
    q_[k] = (1 - alpha) * q_[k] + alpha * (rewards[p] + discount_ * vnext[p]);
    after_update(s, ip, a);
  }
}

void OwnActionLearner::stage_joint_policy(StateId s, std::span<double> out) {
  std::vector<double> marg(first_[static_cast<std::size_t>(s) * n_ + n_] -
                           first_[static_cast<std::size_t>(s) * n_]);
  stage_strategies(s, marg);
  const int joints = game_->num_joint_actions(s);
  for (int j = 0; j < joints; ++j) {
    double pr = 1;
    for (std::size_t p = 0; p < n_; ++p) {
      int ip = static_cast<int>(p);
      pr *= marg[slot(s, ip) - slot(s, 0) + local_action(*game_, s, j, ip)];
    }
    out[j] = pr;
  }
}

void OwnActionLearner::save(StateWriter& w) const {
  w.tag("own_q");
  w.f64s(q_);
  w.tag("own_visits");
  w.u64s(visits_);
}

void OwnActionLearner::load(StateReader& r) {
  r.tag("own_q");
  r.finite_f64s(q_, "own_q");
  r.tag("own_visits");
  r.u64s(visits_);
}

int IndependentQLearner::exploit(StateId s, Rng& /*rng*/) {
  int joint = 0;
  for (std::size_t p = 0; p < n_; ++p) {
    auto own = own_q(s, static_cast<int>(p));
    joint = joint * static_cast<int>(own.size()) + argmax(own);
  }
  return joint;
}

void IndependentQLearner::stage_strategies(StateId s, std::span<double> out) {
  std::fill(out.begin(), out.end(), 0.0);
  std::size_t first = 0;
  for (std::size_t p = 0; p < n_; ++p) {
    auto own = own_q(s, static_cast<int>(p));
    out[first + argmax(own)] = 1.0;
    first += own.size();
  }
}

}  // namespace nashgrid
