#include "nashgrid/equilibrium/nplayer_pure.h"

#include "nashgrid/core/error.h"
#include "nashgrid/core/rational.h"

namespace nashgrid {

template <class T>
std::span<const std::size_t> PureEquilibriumMarks::find(std::span<const int> num_actions,
                                                        std::span<const T> payoffs) {
  const int n = static_cast<int>(num_actions.size());
  std::size_t profiles = 1;
  for (int k : num_actions) profiles *= static_cast<std::size_t>(k);
  if (n == 0 || payoffs.size() != profiles * static_cast<std::size_t>(n))
    throw Error("pure equilibria: payoffs do not match the actions");
  if (n > 255) throw Error("pure equilibria: more than 255 players");
  marks_.assign(profiles, 0);
  std::size_t stride = profiles;  // index step of one action of player p
  for (int p = 0; p < n; ++p) {
    const std::size_t m = static_cast<std::size_t>(num_actions[p]);
    stride /= m;
    const std::size_t block = m * stride;
    for (std::size_t outer = 0; outer < profiles; outer += block)
      for (std::size_t inner = 0; inner < stride; ++inner) {
        const std::size_t base = outer + inner;
        const T* best = &payoffs[base * n + p];
        for (std::size_t a = 1; a < m; ++a) {
          const T& u = payoffs[(base + a * stride) * n + p];
          if (u > *best) best = &u;
        }
        for (std::size_t a = 0; a < m; ++a) {
          const std::size_t k = base + a * stride;
          if (!(payoffs[k * n + p] < *best)) ++marks_[k];
        }
      }
  }
  found_.clear();
  for (std::size_t k = 0; k < profiles; ++k)
    if (marks_[k] == n) found_.push_back(k);
  return found_;
}

template std::span<const std::size_t> PureEquilibriumMarks::find<double>(std::span<const int>,
                                                                         std::span<const double>);
template std::span<const std::size_t> PureEquilibriumMarks::find<Rational>(std::span<const int>,
                                                                           std::span<const Rational>);

}  // namespace nashgrid
