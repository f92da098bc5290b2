// Pure Nash equilibria of an n-player game in one pass per player, linear in the number of
// pure profiles: for every player p and every profile of the others, the actions of p that
// attain p's best payoff against it are marked; a profile marked by all n players is a pure
// equilibrium (no player has a strictly better deviation). Payoffs are compared exactly, so
// the answer is exact for whatever numbers are given (doubles included). Works on the raw
// [profile * n + player] layout of NormalFormGame without copying it, and reuses its buffer.
#pragma once

#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

#include "nashgrid/equilibrium/normal_form.h"

namespace nashgrid {

class PureEquilibriumMarks {
 public:
  // The pure equilibria of the game, as profile indices in increasing order (player 0's
  // action most significant, as in NormalFormGame). The span stays valid until the next call.
  template <class T>
  std::span<const std::size_t> find(std::span<const int> num_actions, std::span<const T> payoffs);
  template <class T>
  std::span<const std::size_t> find(const NormalFormGame<T>& game) {
    return find<T>(game.num_actions(), game.payoffs());
  }

 private:
  std::vector<std::uint8_t> marks_;
  std::vector<std::size_t> found_;
};

}  // namespace nashgrid
