// Internal: the pivoting engine shared by Lemke-Howson and vertex enumeration. A dictionary
// x_B + D x_N = rhs of the best-response polytope {z >= 0, M z <= 1} with the lexicographic
// minimum-ratio rule (Dantzig, Orden & Wolfe 1955), which makes every pivot well defined on
// degenerate inputs. Integer entries use Bareiss / "integer pivoting" (von Stengel 2007,
// "Equilibrium computation for two-player games", sec. 3.5): the stored entries are the true
// ones times the basis determinant, so they stay integers and the arithmetic is exact.
#pragma once

#include <gmpxx.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <type_traits>
#include <vector>

namespace nashgrid::detail {

// Thrown by the 64-bit integer engine when a value leaves int64; the caller retries in GMP.
struct IntegerOverflow {};

__extension__ typedef __int128 Int128;  // products of two int64 entries
__extension__ typedef unsigned __int128 UInt128;

// Exact division by a positive d without a division instruction (which costs 40-90 cycles
// on common x86 cores and dominated vertex enumeration): with d = 2^s d', d' odd,
// v / d = (v / 2^s) * inverse(d') modulo 2^128, and since |v / d| < 2^127 that residue,
// read as a signed number, is the quotient itself (Granlund & Montgomery 1994, sec. 9).
struct ExactDivisor {
  int shift = 0;
  UInt128 inverse = 1;
  explicit ExactDivisor(std::int64_t d) {
    const auto u = static_cast<std::uint64_t>(d);
    shift = __builtin_ctzll(u);
    const UInt128 odd = u >> shift;
    UInt128 x = odd;                               // correct to 3 bits: odd * odd = 1 mod 8
    for (int k = 0; k < 6; ++k) x *= 2 - odd * x;  // Newton: bits double each step
    inverse = x;
  }
  Int128 divide(Int128 v) const { return static_cast<Int128>(static_cast<UInt128>(v >> shift) * inverse); }
};

// Tolerance of the double engine. Payoffs are first scaled into [1, 2] per player, so this is
// relative to the payoff range.
inline constexpr double kPivotEps = 1e-11;

template <class Num>
class LexDictionary {
 public:
  static_assert(std::is_same_v<Num, double> || std::is_same_v<Num, std::int64_t> ||
                    std::is_same_v<Num, mpz_class>,
                "number types of the pivoting engine");

  // `rows` slack variables numbered slack_first.. are basic (one per constraint, in the lex
  // order of the perturbation); `cols` decision variables numbered decision_first.. are
  // nonbasic. Every right-hand side is 1; set the constraint matrix with coef() afterwards.
  void init(int rows, int cols, int slack_first, int decision_first) {
    rows_ = rows;
    cols_ = cols;
    stride_ = cols + 1;
    slack_first_ = slack_first;
    a_.resize(static_cast<std::size_t>(rows) * stride_);
    basis_.resize(rows);
    cobasis_.resize(cols);
    where_.resize(rows + cols);
    for (int i = 0; i < rows; ++i) {
      basis_[i] = slack_first + i;
      where_[slack_first + i] = i;
      at(i, 0) = 1;
    }
    for (int c = 0; c < cols; ++c) {
      cobasis_[c] = decision_first + c;
      where_[decision_first + c] = -(c + 1);
    }
    det_ = 1;
    zero_ = 0;
  }

  int rows() const { return rows_; }
  int cols() const { return cols_; }
  // Coefficient of nonbasic column c in row i (valid right after init, before pivoting).
  Num& coef(int i, int c) { return at(i, 1 + c); }

  bool is_basic(int var) const { return where_[var] >= 0; }
  int row_of(int var) const { return where_[var]; }
  int col_of(int var) const { return -where_[var] - 1; }
  int basic_var(int row) const { return basis_[row]; }
  int nonbasic_var(int col) const { return cobasis_[col]; }
  // Value of a basic variable is rhs(row) / det().
  const Num& rhs(int row) const { return a_[static_cast<std::size_t>(row) * stride_]; }
  const Num& det() const { return det_; }
  // Value numerator of any variable (0 when nonbasic).
  const Num& value_num(int var) const { return is_basic(var) ? rhs(where_[var]) : zero_; }

  static int sign(const Num& x) {
    if constexpr (std::is_same_v<Num, double>) {
      return x > kPivotEps ? 1 : (x < -kPivotEps ? -1 : 0);
    } else if constexpr (std::is_same_v<Num, std::int64_t>) {
      return x > 0 ? 1 : (x < 0 ? -1 : 0);
    } else {
      return sgn(x);
    }
  }

  // Row leaving when nonbasic column c enters, by the lexicographic minimum-ratio rule;
  // -1 when no entry of the column is positive (an unbounded edge).
  int lex_min_ratio(int c) {
    if constexpr (!std::is_same_v<Num, double>) {
      if (rows_ <= kMaxPrefilterRows) return lex_min_ratio_prefiltered(c);
    }
    return lex_min_ratio_exact(c, nullptr);
  }

  // The exact rule over the rows with a positive entry in column c (the reference the fast
  // path of lex_min_ratio is tested against), or only over the rows flagged in `among`.
  int lex_min_ratio_exact(int c, const bool* among = nullptr) {
    int best = -1;
    for (int i = 0; i < rows_; ++i) {
      if (among ? !among[i] : sign(at(i, 1 + c)) <= 0) continue;
      if (best < 0 || lex_compare(i, best, c) < 0) best = i;
    }
    return best;
  }

  // Exchanges the basic variable of row r with the nonbasic variable of column c.
  void pivot(int r, int c) {
    const int pc = 1 + c;
    if constexpr (std::is_same_v<Num, double>) {
      double* row_r = &at(r, 0);
      const double inv = 1.0 / row_r[pc];
      for (int j = 0; j < stride_; ++j) row_r[j] *= inv;
      row_r[pc] = inv;
      for (int i = 0; i < rows_; ++i) {
        if (i == r) continue;
        double* row_i = &at(i, 0);
        const double ic = row_i[pc];
        if (ic == 0.0) continue;
        for (int j = 0; j < stride_; ++j) row_i[j] -= ic * row_r[j];
        row_i[pc] = -ic * inv;
      }
    } else if constexpr (std::is_same_v<Num, std::int64_t>) {
      const std::int64_t* row_r = &at(r, 0);
      const std::int64_t p = row_r[pc];
      const std::int64_t d = det_;  // positive: every pivot element is
      const ExactDivisor div(d);
      for (int i = 0; i < rows_; ++i) {
        if (i == r) continue;
        std::int64_t* row_i = &at(i, 0);
        const std::int64_t ic = row_i[pc];
        for (int j = 0; j < stride_; ++j) {
          if (j == pc) continue;
          Int128 v = static_cast<Int128>(row_i[j]) * p - static_cast<Int128>(ic) * row_r[j];
          if (d != 1) v = div.divide(v);  // exact (Bareiss)
          if (v < -std::numeric_limits<std::int64_t>::max() || v > std::numeric_limits<std::int64_t>::max())
            throw IntegerOverflow{};
          row_i[j] = static_cast<std::int64_t>(v);
        }
        row_i[pc] = -ic;
      }
      at(r, pc) = d;
      det_ = p;
    } else {
      tmp_p_ = at(r, pc);
      for (int i = 0; i < rows_; ++i) {
        if (i == r) continue;
        tmp_ic_ = at(i, pc);
        for (int j = 0; j < stride_; ++j) {
          if (j == pc) continue;
          mpz_mul(tmp_.get_mpz_t(), at(i, j).get_mpz_t(), tmp_p_.get_mpz_t());
          mpz_submul(tmp_.get_mpz_t(), tmp_ic_.get_mpz_t(), at(r, j).get_mpz_t());
          mpz_divexact(at(i, j).get_mpz_t(), tmp_.get_mpz_t(), det_.get_mpz_t());
        }
        mpz_neg(at(i, pc).get_mpz_t(), tmp_ic_.get_mpz_t());
      }
      at(r, pc) = det_;
      det_ = tmp_p_;
    }
    const int leaving = basis_[r], entering = cobasis_[c];
    basis_[r] = entering;
    cobasis_[c] = leaving;
    where_[entering] = r;
    where_[leaving] = -(c + 1);
  }

  // Bit set of the basic variables (for at most 64 variables).
  std::uint64_t basis_mask() const {
    std::uint64_t m = 0;
    for (int v : basis_) m |= std::uint64_t{1} << v;
    return m;
  }

 private:
  static constexpr int kMaxPrefilterRows = 64;

  static double approximate(const Num& x) {
    if constexpr (std::is_same_v<Num, std::int64_t>)
      return static_cast<double>(x);
    else
      return x.get_d();  // truncates: relative error below 2^-52
  }

  // Integer engines: the first component of the ratio (rhs / entry) compared in doubles, which
  // is branch-light and needs no wide products; only rows whose double ratio is within a
  // relative 1e-12 of the smallest (a true tie, or too close to call in doubles) go to the
  // exact lexicographic comparison. Converting and dividing cost at most 3 roundings (relative
  // error < 5e-16 each way), so a row more than 1e-12 above the smallest is truly larger; an
  // exact zero stays exactly zero. Entries beyond the double range (GMP) take the exact rule
  // throughout. Same result as the exact rule, always.
  int lex_min_ratio_prefiltered(int c) {
    double ratio[kMaxPrefilterRows];
    double smallest = std::numeric_limits<double>::infinity();
    int best = -1;
    for (int i = 0; i < rows_; ++i) {
      const Num& e = at(i, 1 + c);
      if (sign(e) <= 0) {
        ratio[i] = std::numeric_limits<double>::infinity();
        continue;
      }
      ratio[i] = approximate(at(i, 0)) / approximate(e);
      if constexpr (!std::is_same_v<Num, std::int64_t>) {
        if (!std::isfinite(ratio[i]) || ratio[i] == 0.0) {
          if (sign(at(i, 0)) != 0 || !std::isfinite(approximate(e))) return lex_min_ratio_exact(c, nullptr);
        }
      }
      if (ratio[i] < smallest) {
        smallest = ratio[i];
        best = i;
      }
    }
    if (best < 0) return -1;
    const double limit = smallest * (1 + 1e-12);
    bool close[kMaxPrefilterRows];
    int count = 0;
    for (int i = 0; i < rows_; ++i) {
      close[i] = ratio[i] <= limit;
      count += close[i];
    }
    return count == 1 ? best : lex_min_ratio_exact(c, close);
  }

  Num& at(int i, int j) { return a_[static_cast<std::size_t>(i) * stride_ + j]; }

  // Column t of the inverse basis matrix, entry in row i: the tableau column of slack t.
  const Num& inverse_entry(int i, int t) const {
    const int var = slack_first_ + t;
    const int w = where_[var];
    if (w >= 0) return w == i ? det_ : zero_;
    return a_[static_cast<std::size_t>(i) * stride_ + (-w)];
  }

  // Sign of a/p - b/q for p, q > 0.
  int compare_ratio(const Num& a, const Num& p, const Num& b, const Num& q) {
    if constexpr (std::is_same_v<Num, double>) {
      // a/p - b/q = (a q - b p) / (p q), compared with kPivotEps * max(1, |a/p|, |b/q|)
      // without dividing (the divisions dominated the ratio tests).
      const double diff = a * q - b * p;
      const double tol = kPivotEps * std::max({p * q, std::abs(a) * q, std::abs(b) * p});
      return diff > tol ? 1 : (diff < -tol ? -1 : 0);
    } else if constexpr (std::is_same_v<Num, std::int64_t>) {
      const Int128 l = static_cast<Int128>(a) * q, r = static_cast<Int128>(b) * p;
      return l > r ? 1 : (l < r ? -1 : 0);
    } else {
      mpz_mul(tmp_.get_mpz_t(), a.get_mpz_t(), q.get_mpz_t());
      mpz_mul(tmp2_.get_mpz_t(), b.get_mpz_t(), p.get_mpz_t());
      const int s = mpz_cmp(tmp_.get_mpz_t(), tmp2_.get_mpz_t());
      return s > 0 ? 1 : (s < 0 ? -1 : 0);
    }
  }

  // Compares rows i and k (both with a positive entry in column c) by the lexicographic
  // ratio (rhs, B^-1 columns in slack order) / entry.
  int lex_compare(int i, int k, int c) {
    const Num& pi = at(i, 1 + c);
    const Num& pk = at(k, 1 + c);
    int s = compare_ratio(at(i, 0), pi, at(k, 0), pk);
    if (s != 0) return s;
    for (int t = 0; t < rows_; ++t) {
      s = compare_ratio(inverse_entry(i, t), pi, inverse_entry(k, t), pk);
      if (s != 0) return s;
    }
    return 0;
  }

  int rows_ = 0, cols_ = 0, stride_ = 1, slack_first_ = 0;
  std::vector<Num> a_;
  std::vector<int> basis_, cobasis_, where_;
  Num det_{1};
  Num zero_{0};
  Num tmp_{0}, tmp2_{0}, tmp_p_{0}, tmp_ic_{0};
};

}  // namespace nashgrid::detail
