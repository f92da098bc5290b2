// What `nashgrid show` prints for a scenario: name and description, the map with its legend,
// the rules in words and the size of the compiled game (or why it was not compiled). Shared
// by the command and the Python package (Scenario.show()).
#pragma once

#include <string>

#include "nashgrid/scenario/scenario.h"

namespace nashgrid {

std::string scenario_summary(const Scenario& scenario);

}  // namespace nashgrid
