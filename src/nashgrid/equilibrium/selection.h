// Selection rules: which one of several equilibria a learner or the analysis uses. Every rule
// is a pure function of the list of equilibria (and the rule's parameters), and ties are broken
// by the list's order (for extreme_equilibria: decreasing lexicographic order of the
// strategies), so the choice is deterministic and documented, never an accident.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <string>
#include <vector>

#include "nashgrid/core/error.h"
#include "nashgrid/core/random.h"
#include "nashgrid/core/rational.h"
#include "nashgrid/equilibrium/normal_form.h"

namespace nashgrid {

// How one equilibrium is chosen among several. Ties under an objective are broken by the
// order in which the equilibria are enumerated (documented per method), which is
// deterministic. Names as written on the command line are given beside each kind.
struct SelectionRule {
  enum class Kind {
    kFirstFromLabel,  // "first" / "first:K": the equilibrium Lemke-Howson reaches from label K
    kMaxWelfare,      // "welfare": max sum of payoffs over all extreme equilibria
    kMaxMin,          // "maxmin": max of the minimum payoff
    kMaxOwn,          // "own:P": max of player P's payoff
    kRandom,          // "random:SEED": a seeded uniform pick among the extreme equilibria
  };
  Kind kind = Kind::kFirstFromLabel;
  int label = 0;           // kFirstFromLabel
  int player = 0;          // kMaxOwn
  std::uint64_t seed = 0;  // kRandom

  // Parses the command-line names above; throws InputError on an unknown name.
  static SelectionRule parse(const std::string& text);
  std::string name() const;
};

namespace detail {

inline double as_double(double v) { return v; }
inline double as_double(const Rational& v) { return v.get_d(); }

inline std::uint64_t mix(std::uint64_t h, std::uint64_t v) {
  h ^= v + 0x9e3779b97f4a7c15ULL + (h << 6) + (h >> 2);
  return h;
}

// Better-than test of the objective rules: exact for Rational; for doubles a value must beat
// the best so far by more than 1e-9 * max(1, |best|).
inline bool better(double v, double best) { return v - best > 1e-9 * std::max(1.0, std::abs(best)); }
inline bool better(const Rational& v, const Rational& best) { return v > best; }

// The rule over `count` candidates whose payoffs are given by payoff(k, p); shared by
// select_equilibrium and the allocation-free path of StageSolver.
template <class T, class Payoff>
std::size_t select_index(std::size_t count, int players, const SelectionRule& rule, Payoff&& payoff) {
  if (count == 0) throw Error("select_equilibrium: no equilibria to choose from");
  using Kind = SelectionRule::Kind;
  if (rule.kind == Kind::kFirstFromLabel) return 0;
  if (rule.kind == Kind::kRandom) {
    std::uint64_t f = mix(0, count);
    for (std::size_t k = 0; k < count; ++k)
      for (int p = 0; p < players; ++p) {
        const float v = static_cast<float>(as_double(payoff(k, p)));
        std::uint32_t bits;
        std::memcpy(&bits, &v, sizeof bits);
        f = mix(f, v == 0.0f ? 0u : bits);  // -0 and +0 alike
      }
    Rng rng(Rng::derive_seed(rule.seed, f));
    return static_cast<std::size_t>(rng.uniform_int(count));
  }
  if (rule.kind == Kind::kMaxOwn && (rule.player < 0 || rule.player >= players))
    throw Error("select_equilibrium: own:" + std::to_string(rule.player) + " but the game has " +
                std::to_string(players) + " players");
  auto objective = [&](std::size_t k) -> T {
    if (rule.kind == Kind::kMaxOwn) return T(payoff(k, rule.player));
    T v = payoff(k, 0);
    for (int p = 1; p < players; ++p) {
      if (rule.kind == Kind::kMaxWelfare)
        v += payoff(k, p);
      else if (payoff(k, p) < v)
        v = payoff(k, p);
    }
    return v;
  };
  std::size_t best = 0;
  T best_value = objective(0);
  for (std::size_t k = 1; k < count; ++k) {
    T v = objective(k);
    if (better(v, best_value)) {
      best = k;
      best_value = std::move(v);
    }
  }
  return best;
}

}  // namespace detail

// The index chosen by `rule` in a non-empty list:
// - kFirstFromLabel: 0 (the list is taken to be in the order the method found them);
// - kMaxWelfare / kMaxMin / kMaxOwn: the first index attaining the maximum (doubles: a later
//   equilibrium must beat the best so far by more than 1e-9 * max(1, |best|), else it ties);
// - kRandom: a uniform index drawn with Rng(Rng::derive_seed(seed, f)), f a fingerprint of the
//   list's size and payoffs (rounded to float), so the same game always gets the same pick,
//   whatever the thread or the order of calls.
// Throws Error on an empty list or an own:P rule with P out of range.
template <class T>
std::size_t select_equilibrium(const std::vector<Equilibrium<T>>& equilibria, const SelectionRule& rule) {
  const int players = equilibria.empty() ? 0 : static_cast<int>(equilibria[0].payoffs.size());
  return detail::select_index<T>(equilibria.size(), players, rule,
                                 [&](std::size_t k, int p) -> const T& { return equilibria[k].payoffs[p]; });
}

}  // namespace nashgrid
