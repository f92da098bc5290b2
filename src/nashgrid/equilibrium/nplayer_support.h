// Mixed equilibria of n-player games by support enumeration (Porter, Nudelman & Shoham 2008,
// "Simple search methods for finding a Nash equilibrium", Games Econ. Behav. 63): support-size
// profiles in order of increasing total size, then increasing imbalance (max - min size); for
// each support profile the indifference system (every supported action of a player pays the
// same value v_p, probabilities sum to one) is solved by Newton's method from seeded starts,
// and a root is accepted only if its strategies are probability vectors and its regret
// (verify.h) is within tolerance. For two players the system is linear and Newton is exact.
#pragma once

#include <chrono>
#include <cstdint>
#include <vector>

#include "nashgrid/equilibrium/normal_form.h"

namespace nashgrid {

struct SupportSearchOptions {
  std::size_t max_equilibria = 1;  // stop after this many (0 = no limit)
  std::size_t max_support_profiles = 200000;
  int newton_starts = 3;  // the uniform start, then seeded random starts
  int newton_iterations = 40;
  std::uint64_t seed = 0;
  double tolerance = 1e-9;  // regret tolerance, relative to the payoff range
  bool skip_pure = false;   // start at total support size n + 1
  // A steady-clock time after which no further support profile is tried (checked every 16);
  // the epoch (the default): none.
  std::chrono::steady_clock::time_point deadline{};
};

struct SupportSearchResult {
  std::vector<Equilibrium<double>> equilibria;  // in search order (as below)
  std::uint64_t support_profiles = 0;           // support profiles whose systems were solved
  // Why support profiles were left untried (the list may lack equilibria of those); kNone also
  // when the search stopped at max_equilibria.
  enum class Stop { kNone, kMaxSupportProfiles, kTimeLimit } stopped = Stop::kNone;
};

// The search below, with what it went through and why it stopped.
SupportSearchResult support_search(const NormalFormGame<double>& game,
                                   const SupportSearchOptions& options = {});

// Equilibria found by the search, in search order (payoffs included). Equilibria that are
// found twice (from different supports) are reported once.
std::vector<Equilibrium<double>> support_search_equilibria(const NormalFormGame<double>& game,
                                                           const SupportSearchOptions& options = {});

}  // namespace nashgrid
