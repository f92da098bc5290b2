// The step to the next combination of a mixed-radix counter, last digit fastest: the order in
// which normal-form games number their action profiles (player 1 most significant) and in
// which the compiler walks joint actions and placements. One definition for every loop that
// walks profiles, so that they all agree on the order.
#pragma once

#include <cstddef>
#include <span>

namespace nashgrid {

// Advances digits (digit i in [0, radix(i))) to the next combination and returns the index
// of the most significant digit that changed (the digits after it are 0 again), or -1 after
// the last combination, when every digit is back to 0.
template <class Digit, class Radix>
int next_combination(std::span<Digit> digits, Radix&& radix) {
  for (std::size_t i = digits.size(); i-- > 0;) {
    if (++digits[i] < static_cast<Digit>(radix(static_cast<int>(i)))) return static_cast<int>(i);
    digits[i] = 0;
  }
  return -1;
}

}  // namespace nashgrid
