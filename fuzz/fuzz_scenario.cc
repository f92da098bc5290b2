// libFuzzer target: the scenario loader (scenario/loader.h) on any bytes as a YAML scenario
// file. A bad file must end in an InputError; anything else (another exception, a crash, a
// leak, a hang, an allocation beyond libFuzzer's -rss_limit_mb) is a finding. A scenario that
// loads is drawn and described (`show`'s text), and a small one compiled into its game (an
// honest ModelError is fine there).
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "nashgrid/core/error.h"
#include "nashgrid/game/compile.h"
#include "nashgrid/scenario/describe.h"
#include "nashgrid/scenario/loader.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  try {
    const auto s = nashgrid::load_scenario_text(text, "fuzz.yaml", {});
    (void)nashgrid::draw_map(s);
    (void)nashgrid::describe_rules(s);
    if (s.num_robots() <= 3 && s.topology.num_cells() <= 16) {
      try {
        (void)nashgrid::compile(s);
      } catch (const nashgrid::ModelError&) {
      }
    }
  } catch (const nashgrid::InputError&) {
  }
  return 0;
}
