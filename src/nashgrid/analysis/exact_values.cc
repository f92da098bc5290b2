#include "nashgrid/analysis/exact_values.h"

#include <limits>

#include "nashgrid/core/error.h"

namespace nashgrid {

namespace {

constexpr ExactValues::Id kEmpty = std::numeric_limits<ExactValues::Id>::max();

std::uint64_t mix(std::uint64_t h, std::uint64_t v) {
  h ^= v + 0x9e3779b97f4a7c15ULL + (h << 6) + (h >> 2);
  return h;
}

std::uint64_t mpz_hash(std::uint64_t h, mpz_srcptr z) {
  const std::size_t n = mpz_size(z);
  h = mix(h, n * 2 + (mpz_sgn(z) < 0 ? 1 : 0));
  for (std::size_t i = 0; i < n; ++i) h = mix(h, mpz_getlimbn(z, static_cast<mp_size_t>(i)));
  return h;
}

}  // namespace

std::uint64_t rational_hash(const Rational& x) {
  std::uint64_t h = mpz_hash(0x51ed270b2e4d0f1dULL, x.get_num_mpz_t());
  h = mpz_hash(h, x.get_den_mpz_t());
  // A final avalanche, so that the low bits (the slot) depend on every limb.
  h ^= h >> 33;
  h *= 0xff51afd7ed558ccdULL;
  h ^= h >> 33;
  return h;
}

ExactValues::ExactValues() { intern(Rational(0)); }

ExactValues::ExactValues(std::size_t size) : ExactValues() { index_.assign(size, 0); }

ExactValues::ExactValues(const std::vector<Rational>& values) : ExactValues() {
  index_.reserve(values.size());
  for (const Rational& x : values) index_.push_back(intern(x));
}

void ExactValues::grow_slots() {
  const std::size_t size = slots_.empty() ? 64 : slots_.size() * 2;
  slots_.assign(size, kEmpty);
  for (Id k = 0; k < static_cast<Id>(table_.size()); ++k) {
    std::size_t at = hash_[k] & (size - 1);
    while (slots_[at] != kEmpty) at = (at + 1) & (size - 1);
    slots_[at] = k;
  }
}

ExactValues::Id ExactValues::intern(const Rational& in) {
  // The caller's rational need not be canonical (Rational(2, 4) stays 2/4): the table's are,
  // so equal values share one id. Integers are canonical already.
  const Rational* px = &in;
  if (mpz_cmp_ui(in.get_den_mpz_t(), 1) != 0) {
    scratch_ = in;
    scratch_.canonicalize();
    px = &scratch_;
  }
  const Rational& x = *px;
  if (2 * (table_.size() + 1) > slots_.size()) grow_slots();
  const std::uint64_t h = rational_hash(x);
  std::size_t at = h & (slots_.size() - 1);
  while (slots_[at] != kEmpty) {
    const Id k = slots_[at];
    if (hash_[k] == h && table_[k] == x) return k;
    at = (at + 1) & (slots_.size() - 1);
  }
  if (table_.size() >= kEmpty) throw ModelError("exact values: more distinct values than fit a 32-bit index");
  const auto k = static_cast<Id>(table_.size());
  table_.push_back(x);
  hash_.push_back(h);
  slots_[at] = k;
  return k;
}

std::vector<Rational> ExactValues::to_vector() const {
  std::vector<Rational> out;
  out.reserve(index_.size());
  for (Id k : index_) out.push_back(table_[k]);
  return out;
}

std::size_t ExactValues::memory_bytes() const {
  std::size_t limbs = 0;
  for (const Rational& x : table_)
    limbs += (mpz_size(x.get_num_mpz_t()) + mpz_size(x.get_den_mpz_t())) * sizeof(mp_limb_t) + 32;
  return index_.capacity() * sizeof(Id) + table_.capacity() * sizeof(Rational) + limbs +
         hash_.capacity() * sizeof(std::uint64_t) + slots_.capacity() * sizeof(Id);
}

bool ExactValues::operator==(const ExactValues& o) const {
  if (size() != o.size()) return false;
  for (std::size_t i = 0; i < size(); ++i)
    if ((*this)[i] != o[i]) return false;
  return true;
}

}  // namespace nashgrid
