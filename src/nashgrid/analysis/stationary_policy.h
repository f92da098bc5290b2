// A stationary (Markov) strategy profile of a stochastic game: in every state, for every
// player, a mixed strategy over that state's legal actions (Fink 1964: discounted games have
// equilibria in such profiles). Stored flat, player after player within a state, exactly as
// StageSolver writes a stage equilibrium, so a solved stage game is copied in one go.
#pragma once

#include <cstddef>
#include <iterator>
#include <span>
#include <vector>

#include "nashgrid/analysis/exact_values.h"
#include "nashgrid/core/rational.h"
#include "nashgrid/game/stochastic_game.h"

namespace nashgrid {

namespace detail {
// The product over the players but `player` of each one's probability of its part of `joint`
// (row-major over the legal actions in s); `player`'s own part is written to `own`. Shared by
// the double and the exact profile, whose strategies read alike.
template <class Number, class Policy>
Number others_probability(const Policy& policy, const StochasticGame& game, StateId s, int joint, int player,
                          int& own) {
  Number prob = 1;
  for (int p = policy.num_players(); p-- > 0;) {
    const int k = game.num_actions(s, p);
    const int a = joint % k;
    joint /= k;
    if (p == player)
      own = a;
    else
      prob *= policy.strategy(s, p)[a];
  }
  return prob;
}
}  // namespace detail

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

// The same profile with exact rational probabilities (for certificates), in the same layout,
// each probability stored as an index into the profile's table of distinct rationals (almost
// every entry of a grid game's profile is 0 or 1: 4 bytes an entry instead of an mpq_t and its
// limbs). Reading gives the Rational itself; writing goes through set() or an Entry.
class ExactPolicy {
 public:
  using Id = ExactValues::Id;
  struct Zero {};
  explicit ExactPolicy(const StochasticGame& game);  // uniform over the legal actions
  ExactPolicy(const StochasticGame& game, Zero);     // every probability 0, to be filled in

  int num_players() const { return n_; }
  StateId num_states() const { return static_cast<StateId>((first_.size() - 1) / n_); }

  // A writable probability: assigning a number (Rational, GMP expression, integer, double)
  // stores it; it reads as the Rational stored.
  class Entry {
   public:
    Entry(ExactPolicy* pi, std::size_t k) : pi_(pi), k_(k) {}
    template <class T>
    Entry& operator=(const T& x) {
      pi_->set_entry(k_, Rational(x));
      return *this;
    }
    Entry& operator=(const Entry& o) {
      pi_->set_entry(k_, o.get());
      return *this;
    }
    const Rational& get() const { return pi_->entry(k_); }
    operator const Rational&() const { return get(); }
    double get_d() const { return get().get_d(); }
    friend int sgn(const Entry& e) { return sgn(e.get()); }
    friend bool operator==(const Entry& e, const Rational& x) { return e.get() == x; }

   private:
    ExactPolicy* pi_;
    std::size_t k_;
  };

  // A run of entries (one player's strategy in a state, or every player's), read-only.
  class ConstStrategy {
   public:
    class iterator {
     public:
      using iterator_category = std::random_access_iterator_tag;
      using value_type = Rational;
      using difference_type = std::ptrdiff_t;
      using pointer = const Rational*;
      using reference = const Rational&;
      iterator() = default;
      iterator(const ExactPolicy* pi, std::size_t k) : pi_(pi), k_(k) {}
      reference operator*() const { return pi_->entry(k_); }
      pointer operator->() const { return &pi_->entry(k_); }
      reference operator[](difference_type d) const { return pi_->entry(k_ + d); }
      iterator& operator++() { return ++k_, *this; }
      iterator operator++(int) { return {pi_, k_++}; }
      iterator& operator--() { return --k_, *this; }
      iterator operator--(int) { return {pi_, k_--}; }
      iterator& operator+=(difference_type d) { return k_ += d, *this; }
      iterator& operator-=(difference_type d) { return k_ -= d, *this; }
      friend iterator operator+(iterator a, difference_type d) { return a += d; }
      friend iterator operator+(difference_type d, iterator a) { return a += d; }
      friend iterator operator-(iterator a, difference_type d) { return a -= d; }
      friend difference_type operator-(const iterator& a, const iterator& b) {
        return static_cast<difference_type>(a.k_) - static_cast<difference_type>(b.k_);
      }
      friend bool operator==(const iterator& a, const iterator& b) { return a.k_ == b.k_; }
      friend auto operator<=>(const iterator& a, const iterator& b) { return a.k_ <=> b.k_; }

     private:
      const ExactPolicy* pi_ = nullptr;
      std::size_t k_ = 0;
    };
    ConstStrategy(const ExactPolicy* pi, std::size_t first, std::size_t last)
        : pi_(pi), first_(first), last_(last) {}
    std::size_t size() const { return last_ - first_; }
    bool empty() const { return last_ == first_; }
    const Rational& operator[](std::size_t a) const { return pi_->entry(first_ + a); }
    Id id(std::size_t a) const { return pi_->index_[first_ + a]; }
    iterator begin() const { return {pi_, first_}; }
    iterator end() const { return {pi_, last_}; }

   private:
    const ExactPolicy* pi_;
    std::size_t first_, last_;
  };

  // The same, writable entry by entry.
  class Strategy {
   public:
    class iterator {
     public:
      using iterator_category = std::forward_iterator_tag;
      using value_type = Rational;
      using difference_type = std::ptrdiff_t;
      using pointer = void;
      using reference = Entry;
      iterator() = default;
      iterator(ExactPolicy* pi, std::size_t k) : pi_(pi), k_(k) {}
      Entry operator*() const { return {pi_, k_}; }
      iterator& operator++() { return ++k_, *this; }
      iterator operator++(int) { return {pi_, k_++}; }
      friend bool operator==(const iterator& a, const iterator& b) { return a.k_ == b.k_; }

     private:
      ExactPolicy* pi_ = nullptr;
      std::size_t k_ = 0;
    };
    Strategy(ExactPolicy* pi, std::size_t first, std::size_t last) : pi_(pi), first_(first), last_(last) {}
    std::size_t size() const { return last_ - first_; }
    bool empty() const { return last_ == first_; }
    Entry operator[](std::size_t a) const { return {pi_, first_ + a}; }
    const Rational& get(std::size_t a) const { return pi_->entry(first_ + a); }
    iterator begin() const { return {pi_, first_}; }
    iterator end() const { return {pi_, last_}; }
    operator ConstStrategy() const { return {pi_, first_, last_}; }

   private:
    ExactPolicy* pi_;
    std::size_t first_, last_;
  };

  Strategy strategy(StateId s, int player) {
    const std::size_t k = static_cast<std::size_t>(s) * n_ + player;
    return {this, first_[k], first_[k + 1]};
  }
  ConstStrategy strategy(StateId s, int player) const {
    const std::size_t k = static_cast<std::size_t>(s) * n_ + player;
    return {this, first_[k], first_[k + 1]};
  }
  // Every player's strategy in s, concatenated player after player.
  Strategy state_strategies(StateId s) {
    const std::size_t k = static_cast<std::size_t>(s) * n_;
    return {this, first_[k], first_[k + n_]};
  }
  ConstStrategy state_strategies(StateId s) const {
    const std::size_t k = static_cast<std::size_t>(s) * n_;
    return {this, first_[k], first_[k + n_]};
  }
  void set(StateId s, int player, int action, const Rational& x) {
    set_entry(first_[static_cast<std::size_t>(s) * n_ + player] + action, x);
  }
  // Probability of joint action `joint` (row-major over the players' legal actions) in s.
  Rational joint_probability(const StochasticGame& game, StateId s, int joint) const;
  // The same without `player`'s factor: the probability the others give their part of
  // `joint`; `player`'s own action in it is written to `own` (player -1: every factor).
  Rational others_probability(const StochasticGame& game, StateId s, int joint, int player, int& own) const;

  // The distinct probabilities (id 0 is 0).
  std::size_t num_distinct() const { return table_.num_distinct(); }
  // Bytes held.
  std::size_t memory_bytes() const;

 private:
  const Rational& entry(std::size_t k) const { return table_.value(index_[k]); }
  void set_entry(std::size_t k, const Rational& x) { index_[k] = table_.intern(x); }
  int n_ = 0;
  std::vector<std::size_t> first_;  // [s * n + p] -> into index_, size S * n + 1
  std::vector<Id> index_;           // ids into table_
  ExactValues table_;               // the distinct probabilities (its own entries unused)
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

}  // namespace nashgrid
