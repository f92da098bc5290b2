// The levels of Nash value iteration's level sweep shared over the ranks of the current
// communicator (core/distributed.h; `mpirun -np K nashgrid analyze`): each rank solves a block
// of every level's states, then one allgather per level gives every rank the new values and
// selected stage equilibria of the whole level, so every rank holds the same data and the
// next level reads the same values whoever solved them: the same bits for any K.
#pragma once

#include <functional>
#include <span>
#include <utility>
#include <vector>

#include "nashgrid/analysis/stationary_policy.h"
#include "nashgrid/core/distributed.h"
#include "nashgrid/game/stochastic_game.h"

namespace nashgrid {

class LevelExchange {
 public:
  explicit LevelExchange(const StochasticGame& game);
  bool shared() const { return comm_.size() > 1; }
  // This rank's part [lo, hi) of a level of `count` states (all of it on one process).
  std::pair<std::size_t, std::size_t> part(std::size_t count) const;
  // After each rank solved its part of `level`: fresh[k * n ..] (the new values of level[k])
  // and the selected strategies of every state of the level reach every rank; foreign(k) is
  // called, in order, for each level[k] another rank solved.
  void exchange(std::span<const StateId> level, std::vector<double>& fresh, StationaryPolicy& policy,
                const std::function<void(std::size_t)>& foreign);
  // At the end of a run: the Q rows (q[joint_offset(s) * n ..]) of every state from the rank
  // that solved it; `levels` as the sweep went (level_first over order).
  void gather_q(std::span<const StateId> order, std::span<const std::size_t> level_first,
                std::vector<double>& q);

 private:
  // Every rank's mine_ (counts_[r] numbers from rank r) into all_, in rank order.
  void gather_mine();
  const StochasticGame& game_;
  Communicator& comm_;
  std::vector<double> mine_, all_;
  std::vector<std::size_t> counts_;
};

}  // namespace nashgrid
