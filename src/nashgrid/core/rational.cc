#include "nashgrid/core/rational.h"

#include <bit>
#include <cctype>
#include <cmath>
#include <cstdint>

namespace nashgrid {

double nearest_double(const Rational& q) {
  const double d = q.get_d();  // truncated toward zero: the nearest is d or its neighbour
  if (!std::isfinite(d)) return d;
  double best = d;
  Rational best_err = abs(rational_from_double(d) - q);
  for (double c : {std::nextafter(d, HUGE_VAL), std::nextafter(d, -HUGE_VAL)}) {
    if (!std::isfinite(c)) continue;
    const Rational err = abs(rational_from_double(c) - q);
    // A tie between two neighbours goes to the one with an even last bit.
    if (err < best_err || (err == best_err && (std::bit_cast<std::uint64_t>(c) & 1) == 0))
      best = c, best_err = err;
  }
  return best;
}

std::string to_string(const Rational& q) {
  Rational c = q;
  c.canonicalize();
  if (c.get_den() == 1) return c.get_num().get_str();
  return c.get_num().get_str() + "/" + c.get_den().get_str();
}

namespace {

bool all_digits(std::string_view s) {
  if (s.empty()) return false;
  for (char c : s)
    if (!std::isdigit(static_cast<unsigned char>(c))) return false;
  return true;
}

std::optional<mpz_class> parse_integer(std::string_view s) {
  bool neg = false;
  if (!s.empty() && (s[0] == '+' || s[0] == '-')) {
    neg = s[0] == '-';
    s.remove_prefix(1);
  }
  if (!all_digits(s)) return std::nullopt;
  mpz_class z(std::string(s), 10);
  return neg ? mpz_class(-z) : z;
}

}  // namespace

std::optional<Rational> parse_rational(std::string_view text) {
  while (!text.empty() && std::isspace(static_cast<unsigned char>(text.front()))) text.remove_prefix(1);
  while (!text.empty() && std::isspace(static_cast<unsigned char>(text.back()))) text.remove_suffix(1);
  if (text.empty()) return std::nullopt;
  if (auto slash = text.find('/'); slash != std::string_view::npos) {
    auto num = parse_integer(text.substr(0, slash));
    std::string_view den_text = text.substr(slash + 1);
    if (!num || !all_digits(den_text)) return std::nullopt;
    mpz_class den(std::string(den_text), 10);
    if (den == 0) return std::nullopt;
    Rational q(*num, den);
    q.canonicalize();
    return q;
  }
  // Decimal: [sign] digits [. digits] [e [sign] digits]
  bool neg = false;
  if (text[0] == '+' || text[0] == '-') {
    neg = text[0] == '-';
    text.remove_prefix(1);
  }
  std::string_view mantissa = text, exponent;
  if (auto e = text.find_first_of("eE"); e != std::string_view::npos) {
    mantissa = text.substr(0, e);
    exponent = text.substr(e + 1);
    if (exponent.empty()) return std::nullopt;
  }
  std::string_view int_part = mantissa, frac_part;
  if (auto dot = mantissa.find('.'); dot != std::string_view::npos) {
    int_part = mantissa.substr(0, dot);
    frac_part = mantissa.substr(dot + 1);
  }
  if (int_part.empty() && frac_part.empty()) return std::nullopt;
  if (!int_part.empty() && !all_digits(int_part)) return std::nullopt;
  if (!frac_part.empty() && !all_digits(frac_part)) return std::nullopt;
  long exp10 = 0;
  if (!exponent.empty()) {
    auto e = parse_integer(exponent);
    if (!e || !e->fits_slong_p() || abs(*e) > 4000) return std::nullopt;
    exp10 = e->get_si();
  }
  std::string digits = std::string(int_part) + std::string(frac_part);
  mpz_class num(digits.empty() ? std::string("0") : digits, 10);
  exp10 -= static_cast<long>(frac_part.size());
  mpz_class scale;
  mpz_ui_pow_ui(scale.get_mpz_t(), 10, static_cast<unsigned long>(exp10 < 0 ? -exp10 : exp10));
  Rational q = exp10 < 0 ? Rational(num, scale) : Rational(num * scale);
  q.canonicalize();
  if (neg) q = -q;
  return q;
}

Rational rational_from_double(double x) {
  Rational q(x);  // GMP converts doubles exactly
  q.canonicalize();
  return q;
}

}  // namespace nashgrid
