#include "nashgrid/equilibrium/selection.h"

#include <charconv>

namespace nashgrid {

namespace {
template <class I>
bool parse_number(const std::string& s, I& out) {
  if (s.empty()) return false;
  auto [ptr, ec] = std::from_chars(s.data(), s.data() + s.size(), out);
  return ec == std::errc() && ptr == s.data() + s.size();
}
[[noreturn]] void bad(const std::string& text) {
  throw InputError(SourceLocation{"", 0, 0, "selection"},
                   "unknown selection rule '" + text +
                       "' (expected first, first:K, welfare, maxmin, own:P or random:SEED)");
}
}  // namespace

SelectionRule SelectionRule::parse(const std::string& text) {
  SelectionRule r;
  const auto colon = text.find(':');
  const std::string head = text.substr(0, colon);
  const std::string arg = colon == std::string::npos ? "" : text.substr(colon + 1);
  const bool has_arg = colon != std::string::npos;
  if (head == "first") {
    r.kind = Kind::kFirstFromLabel;
    if (has_arg && (!parse_number(arg, r.label) || r.label < 0)) bad(text);
  } else if (head == "welfare" && !has_arg) {
    r.kind = Kind::kMaxWelfare;
  } else if (head == "maxmin" && !has_arg) {
    r.kind = Kind::kMaxMin;
  } else if (head == "own" && has_arg) {
    r.kind = Kind::kMaxOwn;
    if (!parse_number(arg, r.player) || r.player < 0) bad(text);
  } else if (head == "random" && has_arg) {
    r.kind = Kind::kRandom;
    if (!parse_number(arg, r.seed)) bad(text);
  } else {
    bad(text);
  }
  return r;
}

std::string SelectionRule::name() const {
  switch (kind) {
    case Kind::kFirstFromLabel:
      return "first:" + std::to_string(label);
    case Kind::kMaxWelfare:
      return "welfare";
    case Kind::kMaxMin:
      return "maxmin";
    case Kind::kMaxOwn:
      return "own:" + std::to_string(player);
    case Kind::kRandom:
      return "random:" + std::to_string(seed);
  }
  return "?";
}

}  // namespace nashgrid
