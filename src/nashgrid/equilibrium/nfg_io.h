// Gambit's strategic-form file format (.nfg, "NFG 1 R"/"NFG 1 D"; Gambit manual, "File
// formats"): both the payoff version (all payoffs listed profile after profile) and the
// outcome version (a list of outcomes, then an outcome number per profile). In both, profiles
// run with the FIRST player's action fastest, unlike NormalFormGame (last player fastest).
// Numbers are read exactly (integers, decimals, "p/q"); anything else, NaN and infinities
// included, is an InputError naming file, line and what was expected.
#pragma once

#include <string>
#include <string_view>

#include "nashgrid/core/rational.h"
#include "nashgrid/equilibrium/normal_form.h"

namespace nashgrid {

// Parses .nfg text; `file` is used in error messages only.
NormalFormGame<Rational> parse_nfg(std::string_view text, const std::string& file = "<nfg>");
NormalFormGame<Rational> read_nfg(const std::string& path);

// The payoff version; numbers as exact rationals ("1/3").
std::string to_nfg(const NormalFormGame<Rational>& game);
// The outcome version: one outcome per profile, named "" (Gambit accepts empty names).
std::string to_nfg_outcomes(const NormalFormGame<Rational>& game);
// Doubles are written exactly, as the rationals they are, with format "NFG 1 R".
std::string to_nfg(const NormalFormGame<double>& game);

// Exact conversion of a game in doubles, and back (rounding to nearest). to_double throws
// InputError (file given) when a payoff is out of the range of double.
NormalFormGame<Rational> to_rational(const NormalFormGame<double>& game);
NormalFormGame<double> to_double(const NormalFormGame<Rational>& game, const std::string& file = "");

}  // namespace nashgrid
