// Reads scenario YAML (yaml-cpp) into a validated Scenario. Every mistake a user can make in a
// scenario file becomes one InputError naming the file, line, column and field; the format is
// documented in docs/scenarios.md.
#pragma once

#include <map>
#include <string>
#include <string_view>
#include <vector>

#include "nashgrid/core/rational.h"
#include "nashgrid/scenario/scenario.h"

namespace nashgrid {

// Parameter values given on the command line (--set NAME=VALUE): name -> exact value. The
// reserved name "discount" overrides the discount.
using ParamOverrides = std::map<std::string, Rational>;

// A built-in name ("paper-1") or a path to a YAML file. Throws InputError with the location.
Scenario load_scenario(const std::string& name_or_path, const ParamOverrides& overrides = {});

// Parses YAML text; `source_name` names it in errors (a path or "<builtin:NAME>").
Scenario load_scenario_text(std::string_view yaml, const std::string& source_name,
                            const ParamOverrides& overrides = {});

// The names declared in the scenario's `parameters:` section, in file order.
std::vector<std::string> parameter_names(const Scenario& scenario);

}  // namespace nashgrid
