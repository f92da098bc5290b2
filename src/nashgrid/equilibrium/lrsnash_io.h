// The input format of lrsnash (lrslib, Avis; "lrsnash" in Avis, Rosenberg, Savani & von
// Stengel 2010) and a reader for its output, so that its extreme equilibria can be compared
// with ours. Input: "m n", a blank line, A row by row, a blank line, B row by row; numbers as
// integers or "p/q". Output: groups separated by blank lines; a line "2 y_1 .. y_n v" is a
// column-player strategy with the row player's payoff v, a line "1 x_1 .. x_m w" a row-player
// strategy with the column player's payoff w; every (x, y) pair within a group is an extreme
// equilibrium (degenerate games give several lines of one kind).
#pragma once

#include <string>
#include <vector>

#include "nashgrid/core/rational.h"
#include "nashgrid/equilibrium/bimatrix.h"

namespace nashgrid {

std::string to_lrsnash_input(const Bimatrix<Rational>& game);
// Doubles are written exactly (every double is a dyadic rational).
std::string to_lrsnash_input(const Bimatrix<double>& game);

// The extreme equilibria listed in lrsnash's output, expanded to pairs (x, y) and with the
// payoffs it reports. Throws Error on lines it cannot read.
std::vector<Equilibrium<Rational>> parse_lrsnash_output(const std::string& text, int rows, int cols);

}  // namespace nashgrid
