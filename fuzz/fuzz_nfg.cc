// libFuzzer target: the .nfg reader (equilibrium/nfg_io.h) on any bytes. A bad file must end in
// an InputError; anything else that escapes (another exception, a crash, a leak, a hang, an
// allocation beyond libFuzzer's -rss_limit_mb) is a finding. A game that reads is written back
// and read again: the same game.
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "nashgrid/core/error.h"
#include "nashgrid/equilibrium/nfg_io.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  try {
    const auto g = nashgrid::parse_nfg(text, "fuzz.nfg");
    const auto again = nashgrid::parse_nfg(nashgrid::to_nfg(g), "again.nfg");
    if (again.num_actions() != g.num_actions() ||
        !std::equal(again.payoffs().begin(), again.payoffs().end(), g.payoffs().begin()))
      __builtin_trap();
  } catch (const nashgrid::InputError&) {
  }
  return 0;
}
