// Text and JSON renderings of a parameter sweep, as `nashgrid sweep` prints them: the start
// values and the selected equilibrium at each listed state for every grid point, the
// parameter values where that equilibrium changes, the set of stage equilibria (and of pure
// equilibria with the state's own value as the unknown) over runs of points and where that
// set changes, and, with a held play (`--play`), where each robot's best deviation from it
// starts or stops paying. JSON keys: "points" (each with "value", "value_exact",
// "start_values", "equilibria", "certified"), "thresholds", "stage_set_thresholds",
// "repeated_set_thresholds", and "play_thresholds" when a play is held.
#pragma once

#include <string>
#include <vector>

#include "nashgrid/analysis/sweep.h"
#include "nashgrid/core/rational.h"

namespace nashgrid {

// What one sweep computed; the pointers must outlive the rendering.
struct SweepReport {
  std::string scenario;
  std::string param;
  Rational from, to, step;
  std::string selection;
  std::vector<std::string> states;  // the labels of the states followed
  const SweepResult* result = nullptr;
  std::string play;  // STATE=A1,A2 as given, or empty
  const std::vector<ForcedPlayThreshold>* play_thresholds = nullptr;
};

std::string sweep_text(const SweepReport& r);
std::string sweep_json(const SweepReport& r);

}  // namespace nashgrid
