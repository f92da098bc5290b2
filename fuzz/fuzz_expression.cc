// libFuzzer target: parameter expressions (scenario/expression.h), as `--set` and every number
// of a scenario reads them, on any bytes. A bad one must end in an InputError at a column
// inside the text; anything else (another exception, a crash, a leak, a hang, an allocation
// beyond libFuzzer's -rss_limit_mb, e.g. from a huge exponent) is a finding.
#include <cstddef>
#include <cstdint>
#include <map>
#include <string>
#include <string_view>

#include "nashgrid/core/error.h"
#include "nashgrid/scenario/expression.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  static const std::map<std::string, nashgrid::Rational> names = {
      {"p", nashgrid::Rational(1, 3)}, {"goal", nashgrid::Rational(100)}, {"q_2", nashgrid::Rational(-7, 4)}};
  const nashgrid::SourceLocation where{"fuzz.yaml", 3, 10, "x"};
  try {
    (void)nashgrid::evaluate_expression(text, names, where);
  } catch (const nashgrid::InputError& e) {
    if (e.where().line != 3 || e.where().column < 10 || e.where().column > 10 + static_cast<int>(size))
      __builtin_trap();
  }
  return 0;
}
