// Normal-form (stage) games for n players, over any number type: payoffs of every pure
// profile, laid out [profile * n + player] with profiles numbered row-major (player 0 most
// significant). This is also the layout in which learners keep Q(s, ·), so a learner's
// table is solved in place, without copying.
#pragma once

#include <cstddef>
#include <span>
#include <string>
#include <vector>

#include "nashgrid/core/odometer.h"

namespace nashgrid {

template <class T>
class NormalFormGame {
 public:
  NormalFormGame() = default;
  explicit NormalFormGame(std::vector<int> num_actions) : num_actions_(std::move(num_actions)) {
    num_profiles_ = 1;
    for (int k : num_actions_) num_profiles_ *= static_cast<std::size_t>(k);
    payoffs_.assign(num_profiles_ * num_actions_.size(), T(0));
  }

  int num_players() const { return static_cast<int>(num_actions_.size()); }
  int num_actions(int player) const { return num_actions_[player]; }
  const std::vector<int>& num_actions() const { return num_actions_; }
  std::size_t num_profiles() const { return num_profiles_; }

  // Index of a pure profile (one action per player).
  std::size_t profile_index(std::span<const int> actions) const {
    std::size_t idx = 0;
    for (std::size_t p = 0; p < num_actions_.size(); ++p)
      idx = idx * static_cast<std::size_t>(num_actions_[p]) + static_cast<std::size_t>(actions[p]);
    return idx;
  }
  // Inverse of profile_index.
  std::vector<int> profile(std::size_t index) const {
    std::vector<int> a(num_actions_.size());
    for (std::size_t p = num_actions_.size(); p-- > 0;) {
      a[p] = static_cast<int>(index % static_cast<std::size_t>(num_actions_[p]));
      index /= static_cast<std::size_t>(num_actions_[p]);
    }
    return a;
  }

  // Steps a (one action per player) to the next profile in index order, the last player
  // fastest; returns the first player whose action changed, or -1 after the last profile
  // (a is then all zeros).
  int next_profile(std::span<int> a) const {
    return next_combination(a, [this](int p) { return num_actions_[static_cast<std::size_t>(p)]; });
  }

  T& payoff(std::size_t profile, int player) { return payoffs_[profile * num_actions_.size() + player]; }
  const T& payoff(std::size_t profile, int player) const {
    return payoffs_[profile * num_actions_.size() + player];
  }
  std::span<T> payoffs() { return payoffs_; }
  std::span<const T> payoffs() const { return payoffs_; }

  // Optional names; empty means "a1, a2, ..." when printed.
  std::vector<std::vector<std::string>> action_names;
  std::vector<std::string> player_names;
  std::string title;

 private:
  std::vector<int> num_actions_;
  std::size_t num_profiles_ = 0;
  std::vector<T> payoffs_;
};

// A mixed-strategy profile and what it pays: strategies[p][a] is player p's probability of
// action a; payoffs[p] is player p's expected payoff under the profile.
template <class T>
struct Equilibrium {
  std::vector<std::vector<T>> strategies;
  std::vector<T> payoffs;
};

}  // namespace nashgrid
