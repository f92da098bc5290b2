// A stationary (Markov) strategy profile of a stochastic game: in every state, for every
// player, a mixed strategy over that state's legal actions (Fink 1964: discounted games have
// equilibria in such profiles). Stored flat, player after player within a state, exactly as
// StageSolver writes a stage equilibrium, so a solved stage game is copied in one go.
#pragma once

#include <cstddef>
#include <span>
#include <vector>

#include "nashgrid/core/rational.h"
#include "nashgrid/game/stochastic_game.h"

namespace nashgrid {

// The layout shared by the double and the exact profile.
template <class T>
class PolicyTable {
 public:
  explicit PolicyTable(const StochasticGame& game);  // uniform over the legal actions
  struct Zero {};
  PolicyTable(const StochasticGame& game, Zero);  // every probability 0, to be filled in

  int num_players() const { return n_; }
  StateId num_states() const { return static_cast<StateId>((first_.size() - 1) / n_); }

  std::span<T> strategy(StateId s, int player) {
    std::size_t k = static_cast<std::size_t>(s) * n_ + player;
    return {probs_.data() + first_[k], probs_.data() + first_[k + 1]};
  }
  std::span<const T> strategy(StateId s, int player) const {
    std::size_t k = static_cast<std::size_t>(s) * n_ + player;
    return {probs_.data() + first_[k], probs_.data() + first_[k + 1]};
  }
  // Every player's strategy in s, concatenated player after player.
  std::span<T> state_strategies(StateId s) {
    std::size_t k = static_cast<std::size_t>(s) * n_;
    return {probs_.data() + first_[k], probs_.data() + first_[k + n_]};
  }
  std::span<const T> state_strategies(StateId s) const {
    std::size_t k = static_cast<std::size_t>(s) * n_;
    return {probs_.data() + first_[k], probs_.data() + first_[k + n_]};
  }
  // Probability of joint action `joint` (row-major over the players' legal actions) in s.
  T joint_probability(const StochasticGame& game, StateId s, int joint) const;
  // The same without `player`'s factor: the probability the others give their part of
  // `joint`; `player`'s own action in it is written to `own` (player -1: every factor).
  T others_probability(const StochasticGame& game, StateId s, int joint, int player, int& own) const;

 protected:
  int n_ = 0;
  std::vector<std::size_t> first_;  // [s * n + p] -> into probs_, size S * n + 1
  std::vector<T> probs_;
};

class StationaryPolicy : public PolicyTable<double> {
 public:
  explicit StationaryPolicy(const StochasticGame& game) : PolicyTable<double>(game) {}
};

// The same profile with exact rational probabilities (for certificates).
class ExactPolicy : public PolicyTable<Rational> {
 public:
  explicit ExactPolicy(const StochasticGame& game) : PolicyTable<Rational>(game) {}
  ExactPolicy(const StochasticGame& game, Zero z) : PolicyTable<Rational>(game, z) {}
};

// A mixed strategy written as small rationals: each probability is replaced by the simplest
// rational within `tolerance` (continued fractions), probabilities below `tolerance` become 0,
// and the largest entry takes up the slack so the strategy sums to exactly 1.
ExactPolicy rationalize(const StochasticGame& game, const StationaryPolicy& policy, double tolerance = 1e-9);
StationaryPolicy to_double(const StochasticGame& game, const ExactPolicy& policy);

// The simplest rational (smallest denominator) in [x - tol, x + tol] (Stern-Brocot search).
Rational simplest_rational_within(double x, double tol);
// The simplest rational in the closed interval [lo, hi] (lo <= hi).
Rational simplest_rational_between(const Rational& lo, const Rational& hi);

extern template class PolicyTable<double>;
extern template class PolicyTable<Rational>;

}  // namespace nashgrid
