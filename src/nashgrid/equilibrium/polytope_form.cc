#include "nashgrid/equilibrium/polytope_form.h"

#include <algorithm>

namespace nashgrid::detail {

void scale_to_unit_range(std::span<const double> in, std::vector<double>& out) {
  out.resize(in.size());
  if (in.empty()) return;
  const auto [lo, hi] = std::minmax_element(in.begin(), in.end());
  const double min = *lo, range = *hi - *lo;
  if (!(range > 0)) {
    std::fill(out.begin(), out.end(), 1.0);
    return;
  }
  const double inv = 1.0 / range;
  for (std::size_t k = 0; k < in.size(); ++k) out[k] = 1.0 + (in[k] - min) * inv;
}

void integer_form(std::span<const Rational> in, std::vector<mpz_class>& out) {
  out.resize(in.size());
  if (in.empty()) return;
  mpz_class l = 1;
  for (const Rational& q : in) mpz_lcm(l.get_mpz_t(), l.get_mpz_t(), q.get_den_mpz_t());
  for (std::size_t k = 0; k < in.size(); ++k) {
    mpz_divexact(out[k].get_mpz_t(), l.get_mpz_t(), in[k].get_den_mpz_t());
    out[k] *= in[k].get_num();
  }
  mpz_class min = *std::min_element(out.begin(), out.end());
  min -= 1;
  for (auto& z : out) z -= min;
}

bool to_int64(const std::vector<mpz_class>& in, std::vector<std::int64_t>& out) {
  // Entries up to 2^20: a d x d basis determinant is then below (2^20 sqrt d)^d, within int64
  // for d <= 2 and usually far below it in practice; overflow is detected and retried anyway.
  constexpr long kMax = 1L << 20;
  out.resize(in.size());
  for (std::size_t k = 0; k < in.size(); ++k) {
    if (!in[k].fits_slong_p() || in[k].get_si() > kMax) return false;
    out[k] = in[k].get_si();
  }
  return true;
}

}  // namespace nashgrid::detail
