// Internal: a map from 64-bit keys (bases or label sets as bit masks) to int, with open
// addressing in reusable arrays, so that enumeration in a hot loop does not allocate once
// warmed up.
#pragma once

#include <cstdint>
#include <vector>

namespace nashgrid::detail {

class MaskMap {
 public:
  // Empties the map; keys must be nonzero.
  void clear() {
    if (slots_.empty()) {
      slots_.assign(64, 0);
      values_.assign(64, 0);
    } else {
      std::fill(slots_.begin(), slots_.end(), 0);
    }
    count_ = 0;
  }
  // Stores key -> value and returns -1 when the key was absent; otherwise changes nothing and
  // returns the value stored with it.
  int insert(std::uint64_t key, int value) {
    if (2 * (count_ + 1) > slots_.size()) grow();
    const std::size_t mask = slots_.size() - 1;
    for (std::size_t h = hash(key) & mask;; h = (h + 1) & mask) {
      if (slots_[h] == key) return values_[h];
      if (slots_[h] == 0) {
        slots_[h] = key;
        values_[h] = value;
        ++count_;
        return -1;
      }
    }
  }
  std::size_t size() const { return count_; }

 private:
  static std::size_t hash(std::uint64_t k) {
    k ^= k >> 33;
    k *= 0xff51afd7ed558ccdULL;
    k ^= k >> 33;
    return static_cast<std::size_t>(k);
  }
  void grow() {
    std::vector<std::uint64_t> old;
    std::vector<int> old_values;
    old.swap(slots_);
    old_values.swap(values_);
    slots_.assign(old.empty() ? 64 : 2 * old.size(), 0);
    values_.assign(slots_.size(), 0);
    count_ = 0;
    for (std::size_t k = 0; k < old.size(); ++k)
      if (old[k] != 0) insert(old[k], old_values[k]);
  }
  std::vector<std::uint64_t> slots_;
  std::vector<int> values_;
  std::size_t count_ = 0;
};

}  // namespace nashgrid::detail
