#include "nashgrid/learning/wolf_phc.h"

#include <algorithm>

namespace nashgrid {

WolfPhcLearner::WolfPhcLearner(const StochasticGame& game, const LearnerOptions& options)
    : OwnActionLearner(game, options) {
  pi_.assign(first_.back(), 0.0);
  for (std::size_t k = 0; k + 1 < first_.size(); ++k)
    for (std::size_t i = first_[k]; i < first_[k + 1]; ++i)
      pi_[i] = 1.0 / static_cast<double>(first_[k + 1] - first_[k]);
  avg_pi_ = pi_;
  counts_.assign(first_.size() - 1, 0);
}

void WolfPhcLearner::after_update(StateId s, int p, int /*a*/) {
  const std::size_t k = static_cast<std::size_t>(s) * n_ + p;
  const std::size_t first = first_[k], m = first_[k + 1] - first_[k];
  auto q = own_q(s, p);
  double* pi = pi_.data() + first;
  double* avg = avg_pi_.data() + first;
  // Average policy (Table 2, step 3).
  const double c = static_cast<double>(++counts_[k]);
  for (std::size_t b = 0; b < m; ++b) avg[b] += (pi[b] - avg[b]) / c;
  if (m < 2) return;
  // Winning when the current policy does better than the average one against Q (step 4).
  double cur = 0, past = 0;
  for (std::size_t b = 0; b < m; ++b) {
    cur += pi[b] * q[b];
    past += avg[b] * q[b];
  }
  const double delta = cur > past ? options_.wolf_delta_win : options_.wolf_delta_lose;
  // Move probability delta / (m - 1) from every other action to the greedy one, never
  // taking an action below 0.
  const int best = argmax(q);
  // The greedy action takes what is left, so the policy sums to 1 up to one rounding
  // instead of drifting over millions of updates.
  double others = 0;
  for (std::size_t b = 0; b < m; ++b) {
    if (static_cast<int>(b) == best) continue;
    pi[b] -= std::min(pi[b], delta / static_cast<double>(m - 1));
    others += pi[b];
  }
  pi[best] = 1 - others;
}

int WolfPhcLearner::exploit(StateId s, Rng& rng) {
  int joint = 0;
  for (std::size_t p = 0; p < n_; ++p) {
    std::size_t k = static_cast<std::size_t>(s) * n_ + p;
    std::span<const double> pi(pi_.data() + first_[k], first_[k + 1] - first_[k]);
    joint = joint * static_cast<int>(pi.size()) + static_cast<int>(rng.sample(pi));
  }
  return joint;
}

void WolfPhcLearner::stage_strategies(StateId s, std::span<double> out) {
  std::size_t k = static_cast<std::size_t>(s) * n_;
  std::copy(pi_.begin() + static_cast<long>(first_[k]), pi_.begin() + static_cast<long>(first_[k + n_]),
            out.begin());
}

void WolfPhcLearner::save(StateWriter& w) const {
  OwnActionLearner::save(w);
  w.tag("wolf_pi");
  w.f64s(pi_);
  w.tag("wolf_avg_pi");
  w.f64s(avg_pi_);
  w.tag("wolf_counts");
  w.u64s(counts_);
}

void WolfPhcLearner::load(StateReader& r) {
  OwnActionLearner::load(r);
  r.tag("wolf_pi");
  r.finite_f64s(pi_, "wolf_pi", true);
  r.tag("wolf_avg_pi");
  r.finite_f64s(avg_pi_, "wolf_avg_pi", true);
  r.tag("wolf_counts");
  r.u64s(counts_);
}

}  // namespace nashgrid
