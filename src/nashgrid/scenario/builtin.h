// The built-in scenarios: the YAML files under scenarios/ embedded in the library at build
// time (see the root CMakeLists.txt), so `nashgrid show paper-1` needs no file on disk.
#pragma once

#include <string>
#include <string_view>
#include <vector>

namespace nashgrid {

// Names in a fixed order: paper-1, paper-2, hu-wellman-gg1, hu-wellman-gg2, then the rest.
std::vector<std::string> builtin_scenario_names();
// The YAML text of a built-in; empty when there is no built-in of that name.
std::string_view builtin_scenario_yaml(const std::string& name);

}  // namespace nashgrid
