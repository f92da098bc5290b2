// Internal: a bimatrix game as the two best-response polytopes P = {x >= 0, B^T x <= 1} and
// Q = {y >= 0, A y <= 1} of von Stengel (2007, sec. 3), which need positive payoffs. Adding a
// constant to, or positively scaling, one player's payoffs leaves the equilibria unchanged, so
// each matrix is mapped to positive numbers first: doubles into [1, 2], rationals to integers.
// Variables (and labels) are numbered 0..m-1 for the row player's actions (x_i, or the slack
// r_i of row i in Q) and m..m+n-1 for the column player's (slack s_j in P, or y_j).
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include "nashgrid/core/rational.h"
#include "nashgrid/equilibrium/lex_dictionary.h"

namespace nashgrid::detail {

// 1 + (M - min) / (max - min), or all ones for a constant matrix.
void scale_to_unit_range(std::span<const double> in, std::vector<double>& out);

// M * lcm(denominators) - min + 1: positive integers with the same best responses.
void integer_form(std::span<const Rational> in, std::vector<mpz_class>& out);

// Copies into int64 when every entry is small enough that a 6x6 or 8x8 pivot is likely to
// stay in range (overflow is still detected exactly); false otherwise.
bool to_int64(const std::vector<mpz_class>& in, std::vector<std::int64_t>& out);

template <class Num>
void init_polytopes(const Num* a, const Num* b, int m, int n, LexDictionary<Num>& p, LexDictionary<Num>& q) {
  p.init(n, m, m, 0);
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < m; ++i) p.coef(j, i) = b[static_cast<std::size_t>(i) * n + j];
  q.init(m, n, 0, m);
  for (int i = 0; i < m; ++i)
    for (int j = 0; j < n; ++j) q.coef(i, j) = a[static_cast<std::size_t>(i) * n + j];
}

}  // namespace nashgrid::detail
