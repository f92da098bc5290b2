// Text and JSON renderings of one solved strategic-form game, as `nashgrid solve` prints them:
// Gambit's "NE,p1,p2,..." lines (and "CE,..." / "CCE,..." for distributions) or a JSON object
// with "equilibria" (each "strategies" and "payoffs") or "distributions", and, where the method
// gives them, "certificate", "value", "restarts", "pivots"; an enumeration bounded by
// --time-limit / --max-vertices / --max-pivots adds "complete" (and "stopped_by" with the count
// visited when a bound cut it short); support on a degenerate two-player game adds
// "degenerate": true and "may_be_incomplete": true (and a "# may be incomplete" line).
#pragma once

#include <cstdint>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "nashgrid/core/rational.h"
#include "nashgrid/equilibrium/normal_form.h"
#include "nashgrid/equilibrium/solve_methods.h"

namespace nashgrid {

struct SolveRenderOptions {
  bool exact = false;     // rationals as n/d; otherwise exact results rounded once to the nearest double
  bool json = false;      // build the JSON object (the text is always built)
  double time_limit = 0;  // the bounds as given, for the incompleteness message
  std::uint64_t max_vertices = 0;
  long max_pivots = 0;
};

struct SolveRendering {
  std::string text;  // the lines for stdout
  nlohmann::json json;
  std::string incomplete;          // why the list is incomplete (a bound cut it short), or empty
  std::vector<std::string> notes;  // for stderr: what the user should know of the result
};

SolveRendering render_solution(const NormalFormGame<Rational>& game, SolveMethod method,
                               const SolveResult& result, const SolveRenderOptions& how);

}  // namespace nashgrid
