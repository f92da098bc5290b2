// Lemke-Howson for bimatrix games (Lemke & Howson 1964), in the formulation of von Stengel
// (2007, "Equilibrium computation for two-player games", sec. 3.3): complementary pivoting on
// the two best-response polytopes from the artificial equilibrium, dropping label k. Pivots use
// the lexicographic ratio rule, so the path is unique and ends at an extreme equilibrium on
// every input, degenerate ones included (all-zero games, ties, constant rows, dominated actions).
// Labels 0..m-1 are the row player's actions, m..m+n-1 the column player's.
#pragma once

#include <vector>

#include "nashgrid/core/rational.h"
#include "nashgrid/equilibrium/bimatrix.h"
#include "nashgrid/equilibrium/normal_form.h"

namespace nashgrid {

// The equilibrium reached by dropping `label` (0 <= label < rows + cols). For doubles the
// path is followed in floating point and the result checked by regret; if the check fails, the
// game is solved again exactly (each double is a rational) and rounded, so the result is always
// an equilibrium. For Rational the arithmetic is exact integer pivoting.
template <class T>
Equilibrium<T> lemke_howson(const Bimatrix<T>& game, int label);

// The distinct equilibria reached from labels 0, 1, ..., m+n-1, in order of the first label
// reaching each.
template <>
Equilibrium<double> lemke_howson(const Bimatrix<double>& game, int label);
template <>
Equilibrium<Rational> lemke_howson(const Bimatrix<Rational>& game, int label);

template <class T>
std::vector<Equilibrium<T>> lemke_howson_all_labels(const Bimatrix<T>& game);

// Exact: the strategies reached from `label` (payoffs not computed).
std::vector<std::vector<Rational>> lemke_howson_exact_strategies(const Bimatrix<Rational>& game, int label);

}  // namespace nashgrid
