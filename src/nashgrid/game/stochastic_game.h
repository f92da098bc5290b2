// The compiled tabular n-player stochastic game (Shapley 1953; the paper's Definition 3):
// joint states, per-state per-player legal actions, a sparse transition law whose entries
// carry exact rational probabilities and rewards beside their doubles, terminal states and
// a discount. Built once (by compile() from a Scenario, or by hand with the builder) and
// then read-only, so solvers and learners on many threads can share one instance.
#pragma once

#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <unordered_map>
#include <vector>

#include "nashgrid/core/rational.h"

namespace nashgrid {

using StateId = std::int32_t;

// One (probability, rewards) pair shared by many transitions; the game interns them, which
// keeps a transition at 8 bytes (a million-state game stays small).
struct OutcomeKind {
  Rational prob_exact;
  double prob = 0;
  std::vector<Rational> reward_exact;  // one per player
  std::vector<double> reward;          // one per player
};

struct Transition {
  StateId next;
  std::uint32_t kind;  // index into StochasticGame::outcome_kind()
};

class StochasticGameBuilder;

class StochasticGame {
 public:
  int num_players() const { return num_players_; }
  StateId num_states() const { return static_cast<StateId>(terminal_.size()); }
  StateId start_state() const { return start_; }
  double discount() const { return discount_; }
  const Rational& discount_exact() const { return discount_exact_; }

  // The game ends on entering a terminal state: it has no actions and is worth 0 from then on.
  bool is_terminal(StateId s) const { return terminal_[s] != 0; }
  StateId num_terminal_states() const {
    StateId count = 0;
    for (auto t : terminal_) count += t != 0 ? 1 : 0;
    return count;
  }

  // Names of every action any player may have (the topology's moves, and "Stay" if used).
  const std::vector<std::string>& action_names() const { return action_names_; }
  // Legal actions of `player` in s, as indices into action_names(); empty when terminal.
  std::span<const std::uint8_t> legal_actions(StateId s, int player) const {
    std::size_t k = static_cast<std::size_t>(s) * num_players_ + player;
    return {actions_.data() + action_first_[k], actions_.data() + action_first_[k + 1]};
  }
  int num_actions(StateId s, int player) const {
    std::size_t k = static_cast<std::size_t>(s) * num_players_ + player;
    return static_cast<int>(action_first_[k + 1] - action_first_[k]);
  }

  // Joint actions of s are numbered row-major over the players' legal-action lists, player 0
  // most significant, as profiles of a NormalFormGame.
  int num_joint_actions(StateId s) const { return static_cast<int>(joint_first_[s + 1] - joint_first_[s]); }
  // Position of (s, joint) in one numbering of all state-joint-action pairs, for learners
  // that keep flat tables.
  std::size_t joint_offset(StateId s) const { return joint_first_[s]; }
  std::size_t total_joint_actions() const { return joint_first_.back(); }

  int joint_index(StateId s, std::span<const int> local_actions) const;
  std::vector<int> local_actions(StateId s, int joint) const;

  std::span<const Transition> transitions(StateId s, int joint) const {
    std::size_t g = joint_first_[s] + static_cast<std::size_t>(joint);
    return {transitions_.data() + transition_first_[g], transitions_.data() + transition_first_[g + 1]};
  }
  const OutcomeKind& outcome_kind(std::uint32_t k) const { return kinds_[k]; }
  std::size_t num_outcome_kinds() const { return kinds_.size(); }
  std::size_t num_transitions() const { return transitions_.size(); }

  // Robot positions (cell indices) in s; cell_labels() names them as the user does.
  std::span<const int> positions(StateId s) const {
    return {positions_.data() + static_cast<std::size_t>(s) * num_players_,
            static_cast<std::size_t>(num_players_)};
  }
  const std::vector<std::string>& cell_labels() const { return cell_labels_; }
  const std::vector<std::string>& player_names() const { return player_names_; }
  // "8,5": the cell labels of the robots' positions, robot 1 first.
  std::string state_label(StateId s) const;
  std::optional<StateId> find_state(std::span<const int> cells) const;
  // Parses "8,5" (cell labels, comma separated); nullopt when no such state exists.
  std::optional<StateId> find_state_by_label(const std::string& text) const;

  // Bytes held by the tables (for reporting and the "fits in memory" check).
  std::size_t memory_bytes() const;

 private:
  friend class StochasticGameBuilder;
  int num_players_ = 0;
  StateId start_ = 0;
  double discount_ = 0;
  Rational discount_exact_;
  std::vector<std::string> action_names_;
  std::vector<std::string> cell_labels_;
  std::vector<std::string> player_names_;
  std::vector<std::uint8_t> terminal_;
  std::vector<int> positions_;               // [s * n + player]
  std::vector<std::uint32_t> action_first_;  // [s * n + player] -> into actions_, size S*n+1
  std::vector<std::uint8_t> actions_;
  std::vector<std::uint64_t> joint_first_;       // [s] -> global joint index, size S+1
  std::vector<std::uint32_t> transition_first_;  // [global joint] -> into transitions_
  std::vector<Transition> transitions_;
  std::vector<OutcomeKind> kinds_;
  std::vector<std::int64_t> position_index_;  // dense lookup positions -> state, or empty
};

// Builds a StochasticGame: declare every state first (positions, terminal flag, legal
// actions), then give the outcomes of each (state, joint action) in increasing order.
// build() checks that every outcome list is non-empty and sums to exactly 1.
class StochasticGameBuilder {
 public:
  StochasticGameBuilder(int num_players, std::vector<std::string> action_names,
                        std::vector<std::string> cell_labels, Rational discount);
  void set_player_names(std::vector<std::string> names);

  StateId add_state(std::span<const int> positions, bool terminal,
                    const std::vector<std::vector<std::uint8_t>>& legal_actions);
  void set_start(StateId s);
  // Outcomes must come in order of (state, joint); several outcomes per joint action are
  // allowed (they are merged when they share next state and rewards).
  void add_outcome(StateId s, int joint, StateId next, const Rational& prob,
                   const std::vector<Rational>& rewards);
  // Throws ModelError naming the state and joint action on any inconsistency.
  StochasticGame build();

 private:
  struct Pending {
    StateId next;
    Rational prob;
    std::vector<Rational> rewards;
  };
  void flush_pending();
  std::uint32_t intern(const Rational& prob, const std::vector<Rational>& rewards);

  StochasticGame g_;
  std::uint64_t current_joint_ = 0;  // global index of the joint action being filled
  std::vector<Pending> pending_;     // [0, pending_count_) in use; the rest kept for reuse
  std::size_t pending_count_ = 0;
  bool start_set_ = false;
  // Kinds by a hash of their doubles; equal hashes are told apart exactly.
  std::unordered_multimap<std::uint64_t, std::uint32_t> intern_index_;
  std::uint32_t last_kind_ = UINT32_MAX;  // consecutive outcomes mostly share their kind
};

}  // namespace nashgrid
