#include "nashgrid/analysis/distributed_sweep.h"

namespace nashgrid {

LevelExchange::LevelExchange(const StochasticGame& game) : game_(game), comm_(current_communicator()) {}

std::pair<std::size_t, std::size_t> LevelExchange::part(std::size_t count) const {
  return block_of(count, comm_.rank(), comm_.size());
}

void LevelExchange::gather_mine() {
  std::size_t total = 0;
  for (std::size_t c : counts_) total += c;
  all_.resize(total);
  comm_.allgatherv(std::span<const double>(mine_), std::span<const std::size_t>(counts_),
                   std::span<double>(all_));
}

void LevelExchange::exchange(std::span<const StateId> level, std::vector<double>& fresh,
                             StationaryPolicy& policy, const std::function<void(std::size_t)>& foreign) {
  if (!shared()) return;
  const auto n = static_cast<std::size_t>(game_.num_players());
  const int K = comm_.size();
  // Per state: its n new values, then every player's selected strategy.
  counts_.assign(K, 0);
  for (int r = 0; r < K; ++r) {
    const auto [lo, hi] = block_of(level.size(), r, K);
    for (std::size_t k = lo; k < hi; ++k) counts_[r] += n + policy.state_strategies(level[k]).size();
  }
  const auto [lo, hi] = part(level.size());
  mine_.clear();
  for (std::size_t k = lo; k < hi; ++k) {
    mine_.insert(mine_.end(), fresh.begin() + static_cast<std::ptrdiff_t>(k * n),
                 fresh.begin() + static_cast<std::ptrdiff_t>((k + 1) * n));
    auto st = policy.state_strategies(level[k]);
    mine_.insert(mine_.end(), st.begin(), st.end());
  }
  gather_mine();
  const double* at = all_.data();
  for (std::size_t k = 0; k < level.size(); ++k) {
    auto st = policy.state_strategies(level[k]);
    if (k >= lo && k < hi) {
      at += n + st.size();
      continue;
    }
    std::copy(at, at + n, fresh.begin() + static_cast<std::ptrdiff_t>(k * n));
    std::copy(at + n, at + n + st.size(), st.begin());
    at += n + st.size();
    foreign(k);
  }
}

void LevelExchange::gather_q(std::span<const StateId> order, std::span<const std::size_t> level_first,
                             std::vector<double>& q) {
  if (!shared()) return;
  const auto n = static_cast<std::size_t>(game_.num_players());
  const int K = comm_.size();
  // Rank r's states: its block of every level, level after level.
  std::vector<std::vector<StateId>> states(K);
  for (std::size_t l = 0; l + 1 < level_first.size(); ++l) {
    const std::size_t b = level_first[l], count = level_first[l + 1] - b;
    for (int r = 0; r < K; ++r) {
      const auto [lo, hi] = block_of(count, r, K);
      for (std::size_t k = lo; k < hi; ++k) states[r].push_back(order[b + k]);
    }
  }
  auto row = [&](StateId s) { return q.begin() + static_cast<std::ptrdiff_t>(game_.joint_offset(s) * n); };
  auto width = [&](StateId s) { return static_cast<std::size_t>(game_.num_joint_actions(s)) * n; };
  counts_.assign(K, 0);
  for (int r = 0; r < K; ++r)
    for (StateId s : states[r]) counts_[r] += width(s);
  mine_.clear();
  for (StateId s : states[comm_.rank()])
    mine_.insert(mine_.end(), row(s), row(s) + static_cast<std::ptrdiff_t>(width(s)));
  gather_mine();
  const double* at = all_.data();
  for (int r = 0; r < K; ++r)
    for (StateId s : states[r]) {
      if (r != comm_.rank()) std::copy(at, at + width(s), row(s));
      at += width(s);
    }
}

}  // namespace nashgrid
