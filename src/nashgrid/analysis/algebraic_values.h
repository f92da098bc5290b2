// Whether the exact values of a mixed stationary equilibrium are rational. With the supports
// fixed, a player's indifference conditions at a repeated mixed state s are polynomial in its
// value v(s): the (m+1) x (m+1) system [M(v) | -v 1; 1^T | -1] (y, 1) = 0 has a solution iff
// its determinant D(v) vanishes (M(v) = the player's Q entries on the supports, linear in v
// through the chance of staying in s). D is found exactly by interpolation; a quadratic D with
// a non-square discriminant proves the value irrational and gives it in closed form.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "nashgrid/analysis/certificate.h"
#include "nashgrid/core/rational.h"
#include "nashgrid/game/stochastic_game.h"

namespace nashgrid {

struct AlgebraicValue {
  StateId state = -1;
  int player = -1;
  std::vector<Rational> polynomial;  // integer coefficients, constant term first
  bool rational = false;             // the root is rational (then `exact` holds it)
  bool proven_irrational = false;
  Rational exact;           // when rational
  std::string closed_form;  // e.g. "2 - sqrt(2)" when quadratic and irrational
  double approx = 0;
  std::string describe() const;  // one sentence
};

// Applies when exactly one state is mixed and play cannot return to it except by staying
// (two players, supports of equal size); then one entry per player. Empty otherwise.
std::vector<AlgebraicValue> algebraic_values(const StochasticGame& game, const Certificate& certificate);

}  // namespace nashgrid
