#include "nashgrid/analysis/exact_linear.h"

#include <utility>

namespace nashgrid {

std::optional<std::vector<Rational>> solve_exact(std::vector<Rational> a, std::vector<Rational> b, int m,
                                                 int k) {
  auto A = [&](int r, int c) -> Rational& { return a[static_cast<std::size_t>(r) * m + c]; };
  auto B = [&](int r, int c) -> Rational& { return b[static_cast<std::size_t>(r) * k + c]; };
  for (int col = 0; col < m; ++col) {
    int piv = -1;
    for (int r = col; r < m; ++r)
      if (sgn(A(r, col)) != 0) {
        piv = r;
        break;
      }
    if (piv < 0) return std::nullopt;
    if (piv != col) {
      for (int c = 0; c < m; ++c) std::swap(A(piv, c), A(col, c));
      for (int c = 0; c < k; ++c) std::swap(B(piv, c), B(col, c));
    }
    Rational inv = 1 / A(col, col);
    for (int c = col; c < m; ++c) A(col, c) *= inv;
    for (int c = 0; c < k; ++c) B(col, c) *= inv;
    for (int r = 0; r < m; ++r) {
      if (r == col || sgn(A(r, col)) == 0) continue;
      Rational f = A(r, col);
      for (int c = col; c < m; ++c)
        if (sgn(A(col, c)) != 0) A(r, c) -= f * A(col, c);
      for (int c = 0; c < k; ++c)
        if (sgn(B(col, c)) != 0) B(r, c) -= f * B(col, c);
    }
  }
  return b;
}

}  // namespace nashgrid
