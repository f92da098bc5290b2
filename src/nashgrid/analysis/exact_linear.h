// Small dense linear systems solved exactly over the rationals (Gaussian elimination with
// pivoting on the first non-zero entry; exact arithmetic needs no numerical pivoting).
// Used for policy evaluation within one strongly connected block and for indifference
// conditions of a stage game with its supports fixed.
#pragma once

#include <optional>
#include <vector>

#include "nashgrid/core/rational.h"

namespace nashgrid {

// Solves A X = B for X (A: m x m row-major, B: m x k row-major). Returns nullopt when A is
// singular. A and B are consumed.
std::optional<std::vector<Rational>> solve_exact(std::vector<Rational> a, std::vector<Rational> b, int m,
                                                 int k);

}  // namespace nashgrid
