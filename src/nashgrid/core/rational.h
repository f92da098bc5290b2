// Exact rationals (GMP's mpq_class) and their text forms. The analysis prints values such as
// 5000/67 exactly; scenario files write probabilities as "1/3" or "0.25", both read exactly.
#pragma once

#include <gmpxx.h>

#include <optional>
#include <string>
#include <string_view>

namespace nashgrid {

using Rational = mpq_class;

// "n/d" in lowest terms, or "n" when the denominator is 1.
std::string to_string(const Rational& q);

// Parses an integer, "n/d", or a finite decimal ("0.25", "-1.5e-3") exactly.
// Returns nullopt when the text is none of those.
std::optional<Rational> parse_rational(std::string_view text);

// The exact rational value of a finite double (every double is a dyadic rational).
Rational rational_from_double(double x);

// The double nearest to q, ties to even (GMP's get_d truncates toward zero, so 9801/100 would
// print as 98.00999...). The one conversion for anything a person or a file sees.
double nearest_double(const Rational& q);
inline double to_double(const Rational& q) { return nearest_double(q); }

}  // namespace nashgrid
