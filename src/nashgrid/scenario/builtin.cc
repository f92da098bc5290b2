#include "nashgrid/scenario/builtin.h"

#include <algorithm>
#include <cstddef>

namespace nashgrid {

namespace detail {
// Generated at build time from scenarios/*.yaml by cmake/embed_scenarios.cmake.
struct EmbeddedScenario {
  const char* name;
  const char* text;
  std::size_t size;
};
extern const EmbeddedScenario kEmbeddedScenarios[];
extern const std::size_t kNumEmbeddedScenarios;
}  // namespace detail

std::vector<std::string> builtin_scenario_names() {
  // The paper's scenarios first, then Hu and Wellman's, then any others alphabetically.
  static const char* const kOrder[] = {"paper-1", "paper-2", "hu-wellman-gg1", "hu-wellman-gg2"};
  std::vector<std::string> all;
  for (std::size_t i = 0; i < detail::kNumEmbeddedScenarios; ++i)
    all.push_back(detail::kEmbeddedScenarios[i].name);
  std::sort(all.begin(), all.end());
  std::vector<std::string> out;
  for (const char* n : kOrder)
    if (std::find(all.begin(), all.end(), n) != all.end()) out.push_back(n);
  for (const auto& n : all)
    if (std::find(out.begin(), out.end(), n) == out.end()) out.push_back(n);
  return out;
}

std::string_view builtin_scenario_yaml(const std::string& name) {
  for (std::size_t i = 0; i < detail::kNumEmbeddedScenarios; ++i)
    if (name == detail::kEmbeddedScenarios[i].name)
      return {detail::kEmbeddedScenarios[i].text, detail::kEmbeddedScenarios[i].size};
  return {};
}

}  // namespace nashgrid
