#include "nashgrid/game/stochastic_game.h"

#include <algorithm>
#include <functional>
#include <sstream>

#include "nashgrid/core/error.h"

namespace nashgrid {

namespace {

// mpq_canonicalize costs a gcd even on canonical input; integers (most rewards) and the
// probabilities compile forms are canonical already.
void canonicalize_if_needed(Rational& x) {
  if (mpz_cmp_ui(x.get_den_mpz_t(), 1) == 0) return;
  x.canonicalize();
}

}  // namespace

int StochasticGame::joint_index(StateId s, std::span<const int> local) const {
  int idx = 0;
  for (int p = 0; p < num_players_; ++p) idx = idx * num_actions(s, p) + local[p];
  return idx;
}

std::vector<int> StochasticGame::local_actions(StateId s, int joint) const {
  std::vector<int> a(num_players_);
  for (int p = num_players_; p-- > 0;) {
    int k = num_actions(s, p);
    a[p] = joint % k;
    joint /= k;
  }
  return a;
}

std::string StochasticGame::state_label(StateId s) const {
  std::string out;
  for (int c : positions(s)) {
    if (!out.empty()) out += ",";
    out += cell_labels_[c];
  }
  return out;
}

std::optional<StateId> StochasticGame::find_state(std::span<const int> cells) const {
  if (static_cast<int>(cells.size()) != num_players_) return std::nullopt;
  std::int64_t key = 0;
  const auto ncells = static_cast<std::int64_t>(cell_labels_.size());
  for (int c : cells) {
    if (c < 0 || c >= ncells) return std::nullopt;
    key = key * ncells + c;
  }
  if (!position_index_.empty()) {
    std::int64_t s = position_index_[key];
    if (s < 0) return std::nullopt;
    return static_cast<StateId>(s);
  }
  for (StateId s = 0; s < num_states(); ++s) {
    auto p = positions(s);
    if (std::equal(p.begin(), p.end(), cells.begin(), cells.end())) return s;
  }
  return std::nullopt;
}

std::optional<StateId> StochasticGame::find_state_by_label(const std::string& text) const {
  std::vector<int> cells;
  std::stringstream ss(text);
  std::string part;
  while (std::getline(ss, part, ',')) {
    auto b = part.find_first_not_of(" \t"), e = part.find_last_not_of(" \t");
    if (b == std::string::npos) return std::nullopt;
    part = part.substr(b, e - b + 1);
    auto it = std::find(cell_labels_.begin(), cell_labels_.end(), part);
    if (it == cell_labels_.end()) return std::nullopt;
    cells.push_back(static_cast<int>(it - cell_labels_.begin()));
  }
  return find_state(cells);
}

std::size_t StochasticGame::memory_bytes() const {
  return terminal_.size() + positions_.size() * sizeof(int) + action_first_.size() * 4 + actions_.size() +
         joint_first_.size() * 8 + transition_first_.size() * 4 + transitions_.size() * sizeof(Transition) +
         position_index_.size() * 8 + kinds_.size() * (sizeof(OutcomeKind) + num_players_ * 48);
}

// ---------------------------------------------------------------------------------------

StochasticGameBuilder::StochasticGameBuilder(int num_players, std::vector<std::string> action_names,
                                             std::vector<std::string> cell_labels, Rational discount) {
  if (num_players < 1) throw ModelError("a game needs at least one player");
  if (action_names.size() > 255) throw ModelError("at most 255 distinct actions are supported");
  if (discount < 0 || discount >= 1) throw ModelError("the discount must lie in [0, 1)");
  g_.num_players_ = num_players;
  g_.action_names_ = std::move(action_names);
  g_.cell_labels_ = std::move(cell_labels);
  g_.discount_exact_ = discount;
  g_.discount_ = discount.get_d();
  for (int p = 0; p < num_players; ++p) g_.player_names_.push_back("robot " + std::to_string(p + 1));
  g_.action_first_.push_back(0);
  g_.joint_first_.push_back(0);
  g_.transition_first_.push_back(0);
}

void StochasticGameBuilder::set_player_names(std::vector<std::string> names) {
  if (static_cast<int>(names.size()) != g_.num_players_)
    throw ModelError("player names: one per player expected");
  g_.player_names_ = std::move(names);
}

StateId StochasticGameBuilder::add_state(std::span<const int> positions, bool terminal,
                                         const std::vector<std::vector<std::uint8_t>>& legal) {
  if (current_joint_ != 0 || pending_count_ != 0)
    throw ModelError("builder: every state must be added before the first outcome");
  const int n = g_.num_players_;
  if (static_cast<int>(positions.size()) != n) throw ModelError("builder: one position per player expected");
  if (g_.terminal_.size() >= static_cast<std::size_t>(INT32_MAX))
    throw ModelError("the game has more states than fit in a 32-bit index");
  auto s = static_cast<StateId>(g_.terminal_.size());
  g_.terminal_.push_back(terminal ? 1 : 0);
  g_.positions_.insert(g_.positions_.end(), positions.begin(), positions.end());
  std::uint64_t joints = 1;
  for (int p = 0; p < n; ++p) {
    if (!terminal) {
      if (static_cast<int>(legal.size()) != n || legal[p].empty())
        throw ModelError("builder: state " + std::to_string(s) + ": player " + std::to_string(p + 1) +
                         " has no legal action");
      for (auto a : legal[p]) {
        if (a >= g_.action_names_.size()) throw ModelError("builder: action index out of range");
        g_.actions_.push_back(a);
      }
      joints *= legal[p].size();
    }
    g_.action_first_.push_back(static_cast<std::uint32_t>(g_.actions_.size()));
  }
  if (terminal) joints = 0;
  g_.joint_first_.push_back(g_.joint_first_.back() + joints);
  return s;
}

void StochasticGameBuilder::set_start(StateId s) {
  if (s < 0 || s >= g_.num_states()) throw ModelError("builder: start state out of range");
  if (g_.is_terminal(s))
    throw ModelError("the start state is terminal: the game would be over before it begins");
  g_.start_ = s;
  start_set_ = true;
}

std::uint32_t StochasticGameBuilder::intern(const Rational& prob, const std::vector<Rational>& rewards) {
  auto same = [&](std::uint32_t k) {
    return g_.kinds_[k].prob_exact == prob && g_.kinds_[k].reward_exact == rewards;
  };
  if (last_kind_ != UINT32_MAX && same(last_kind_)) return last_kind_;
  // Hashing the doubles (not the exact text) keeps interning cheap; exact comparison decides.
  std::uint64_t h = std::hash<double>{}(prob.get_d());
  for (const auto& r : rewards) h = h * 1000003u ^ std::hash<double>{}(r.get_d());
  auto [lo, hi] = intern_index_.equal_range(h);
  for (auto it = lo; it != hi; ++it)
    if (same(it->second)) return last_kind_ = it->second;
  OutcomeKind k;
  k.prob_exact = prob;
  k.prob = prob.get_d();
  k.reward_exact = rewards;
  for (const auto& r : rewards) k.reward.push_back(r.get_d());
  auto id = static_cast<std::uint32_t>(g_.kinds_.size());
  g_.kinds_.push_back(std::move(k));
  intern_index_.emplace(h, id);
  return last_kind_ = id;
}

void StochasticGameBuilder::flush_pending() {
  // Merge outcomes with the same next state and rewards; keep first-appearance order. The
  // pending entries are reused from one joint action to the next (their rationals keep
  // their storage), so a certain move costs no allocation.
  std::size_t kept = 0;
  for (std::size_t i = 0; i < pending_count_; ++i) {
    Pending& o = pending_[i];
    std::size_t m = 0;
    while (m < kept && !(pending_[m].next == o.next && pending_[m].rewards == o.rewards)) ++m;
    if (m == kept) {
      if (m != i) std::swap(pending_[m], o);
      ++kept;
    } else {
      pending_[m].prob += o.prob;
    }
  }
  for (std::size_t i = 0; i < kept; ++i) {
    const Pending& m = pending_[i];
    if (sgn(m.prob) == 0) continue;
    g_.transitions_.push_back({m.next, intern(m.prob, m.rewards)});
  }
  if (g_.transitions_.size() > UINT32_MAX)
    throw ModelError("the game has more transitions than fit in memory limits");
  g_.transition_first_.push_back(static_cast<std::uint32_t>(g_.transitions_.size()));
  pending_count_ = 0;
}

void StochasticGameBuilder::add_outcome(StateId s, int joint, StateId next, const Rational& prob,
                                        const std::vector<Rational>& rewards) {
  if (s < 0 || s >= g_.num_states()) throw ModelError("builder: outcome for an unknown state");
  if (joint < 0 || joint >= g_.num_joint_actions(s))
    throw ModelError("builder: state " + g_.state_label(s) + ": joint action out of range");
  if (next < 0 || next >= g_.num_states()) throw ModelError("builder: outcome leads to an unknown state");
  if (prob < 0 || prob > 1)
    throw ModelError("state " + g_.state_label(s) + ": probability " + to_string(prob) +
                     " is outside [0, 1]");
  if (static_cast<int>(rewards.size()) != g_.num_players_)
    throw ModelError("builder: one reward per player expected");
  std::uint64_t g = g_.joint_first_[s] + static_cast<std::uint64_t>(joint);
  if (g < current_joint_) throw ModelError("builder: outcomes must come in (state, joint action) order");
  if (current_joint_ == 0 && pending_count_ == 0 && g_.transitions_.empty()) {
    // The first outcome: every state is known, so is the number of joint actions. Reserved at
    // once (a transition each at least) instead of grown by doubling: on a million-state room
    // the doublings copied and faulted in about twice the final tables.
    g_.transition_first_.reserve(g_.transition_first_.size() + g_.joint_first_.back());
    g_.transitions_.reserve(g_.joint_first_.back());
  }
  if (g > current_joint_) {
    if (pending_count_ == 0 || g != current_joint_ + 1)
      throw ModelError("builder: a joint action before state " + g_.state_label(s) + ", joint action " +
                       std::to_string(joint) + " was given no outcome");
    flush_pending();
    ++current_joint_;
  }
  if (pending_count_ == pending_.size()) pending_.emplace_back();
  Pending& o = pending_[pending_count_++];
  o.next = next;
  o.prob = prob;
  o.rewards.resize(rewards.size());
  for (std::size_t p = 0; p < rewards.size(); ++p) o.rewards[p] = rewards[p];
  // Canonical form, so that exact comparison when interning sees 2/4 and 1/2 as equal.
  canonicalize_if_needed(o.prob);
  for (auto& r : o.rewards) canonicalize_if_needed(r);
}

StochasticGame StochasticGameBuilder::build() {
  if (!start_set_) throw ModelError("builder: no start state");
  if (g_.joint_first_.back() > 0) {
    if (current_joint_ + 1 != g_.joint_first_.back() || pending_count_ == 0)
      throw ModelError("builder: some joint actions were given no outcome");
    flush_pending();
  }
  // Every joint action's probabilities sum to exactly 1 (one outcome of probability 1: at once).
  std::vector<char> kind_certain(g_.kinds_.size());
  for (std::size_t k = 0; k < g_.kinds_.size(); ++k) kind_certain[k] = g_.kinds_[k].prob_exact == 1;
  Rational total;
  for (StateId s = 0; s < g_.num_states(); ++s) {
    for (int j = 0; j < g_.num_joint_actions(s); ++j) {
      auto ts = g_.transitions(s, j);
      if (ts.empty())
        throw ModelError("state " + g_.state_label(s) + ": joint action " + std::to_string(j) +
                         " has no outcome");
      if (ts.size() == 1 && kind_certain[ts[0].kind]) continue;
      total = 0;
      for (const auto& t : ts) total += g_.kinds_[t.kind].prob_exact;
      if (total != 1)
        throw ModelError("state " + g_.state_label(s) + ": the outcome probabilities of joint action " +
                         std::to_string(j) + " sum to " + to_string(total) + ", not 1");
    }
  }
  // Dense position lookup when it is small enough (cells^n <= 64M entries).
  const double ncells = static_cast<double>(g_.cell_labels_.size());
  double entries = 1;
  for (int p = 0; p < g_.num_players_; ++p) entries *= ncells;
  if (entries <= 64.0 * 1024 * 1024 && !g_.cell_labels_.empty()) {
    g_.position_index_.assign(static_cast<std::size_t>(entries), -1);
    for (StateId s = 0; s < g_.num_states(); ++s) {
      std::int64_t key = 0;
      for (int c : g_.positions(s)) key = key * static_cast<std::int64_t>(ncells) + c;
      g_.position_index_[key] = s;
    }
  }
  return std::move(g_);
}

}  // namespace nashgrid
