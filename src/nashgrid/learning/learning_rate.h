// Learning-rate schedules for tabular learners. The default is Hu & Wellman's (2003, Sec. 4)
// alpha = 1 / n(s, a), n counting the visits of the updated entry, which meets the
// Robbins-Monro conditions; a constant and a polynomially decaying rate are options.
#pragma once

#include <cmath>
#include <cstdint>
#include <string>

namespace nashgrid {

struct LearningRate {
  enum class Kind {
    kVisits,      // "visits": alpha_n = 1 / n
    kConstant,    // "constant:A": alpha_n = A
    kPolynomial,  // "poly:A,W": alpha_n = A / n^W (Even-Dar & Mansour 2003), 0.5 < W <= 1
  };
  Kind kind = Kind::kVisits;
  double scale = 1.0;     // A
  double exponent = 1.0;  // W

  // n >= 1 is the number of updates of the entry so far, this one included.
  double operator()(std::uint64_t n) const {
    switch (kind) {
      case Kind::kVisits:
        return 1.0 / static_cast<double>(n);
      case Kind::kConstant:
        return scale;
      case Kind::kPolynomial:
        return scale / std::pow(static_cast<double>(n), exponent);
    }
    return 0;
  }

  // Parses the names above; throws InputError (field "--alpha") on anything else.
  static LearningRate parse(const std::string& text);
  std::string name() const;
};

}  // namespace nashgrid
