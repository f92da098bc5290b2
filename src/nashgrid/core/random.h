// The one source of randomness: a small, portable generator (xoshiro256**, seeded through
// splitmix64) with its own integer and real draws, so that the same seed gives the same
// numbers on every compiler and standard library (std:: distributions do not promise that).
#pragma once

#include <array>
#include <cstdint>
#include <span>

namespace nashgrid {

// splitmix64's output function: a bijection of 64-bit words in which every output bit depends
// on every input bit. The generator's seeding, Zobrist keys and hashes of profiles use it.
inline std::uint64_t mix64(std::uint64_t x) {
  x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ULL;
  x = (x ^ (x >> 27)) * 0x94d049bb133111ebULL;
  return x ^ (x >> 31);
}

class Rng {
 public:
  explicit Rng(std::uint64_t seed = 0) { reseed(seed); }
  void reseed(std::uint64_t seed);

  std::uint64_t next_u64();
  // Uniform in [0, 1) with 53 random bits.
  double uniform01() { return static_cast<double>(next_u64() >> 11) * 0x1.0p-53; }
  // Uniform in {0, ..., n-1}; n >= 1. Unbiased (Lemire's multiply-and-reject).
  std::uint64_t uniform_int(std::uint64_t n);
  // An index drawn with probability weights[i] / sum(weights); weights >= 0, sum > 0.
  // Returns the last index with positive weight if rounding leaves the draw past the end.
  std::size_t sample(std::span<const double> weights);

  // An independent stream for sub-task k (a seed, a worker's job); depends only on
  // (seed, k), never on scheduling, so parallel runs give the same result as serial ones.
  static std::uint64_t derive_seed(std::uint64_t seed, std::uint64_t k);

  // The full generator state, so a checkpointed run resumes the very same stream.
  std::array<std::uint64_t, 4> state() const { return {s_[0], s_[1], s_[2], s_[3]}; }
  void set_state(const std::array<std::uint64_t, 4>& s) {
    for (int i = 0; i < 4; ++i) s_[i] = s[i];
  }

 private:
  std::uint64_t s_[4];
};

}  // namespace nashgrid
