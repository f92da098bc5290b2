#include "nashgrid/learning/learning_rate.h"

#include <cstdio>
#include <cstdlib>

#include "nashgrid/core/error.h"

namespace nashgrid {

namespace {
double parse_number(const std::string& text, const std::string& whole) {
  char* end = nullptr;
  double v = std::strtod(text.c_str(), &end);
  if (text.empty() || end != text.c_str() + text.size() || !std::isfinite(v))
    throw InputError({"", 0, 0, "--alpha"}, "'" + whole + "': '" + text + "' is not a number");
  return v;
}
std::string short_number(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  return buf;
}
}  // namespace

LearningRate LearningRate::parse(const std::string& text) {
  LearningRate r;
  if (text == "visits") return r;
  auto colon = text.find(':');
  std::string head = text.substr(0, colon);
  std::string rest = colon == std::string::npos ? "" : text.substr(colon + 1);
  if (head == "constant" && colon != std::string::npos) {
    r.kind = Kind::kConstant;
    r.scale = parse_number(rest, text);
    if (!(r.scale > 0 && r.scale <= 1))
      throw InputError({"", 0, 0, "--alpha"}, "'" + text + "': a constant rate must lie in (0, 1]");
    return r;
  }
  if (head == "poly" && colon != std::string::npos) {
    auto comma = rest.find(',');
    if (comma == std::string::npos)
      throw InputError({"", 0, 0, "--alpha"}, "'" + text + "': expected poly:A,W");
    r.kind = Kind::kPolynomial;
    r.scale = parse_number(rest.substr(0, comma), text);
    r.exponent = parse_number(rest.substr(comma + 1), text);
    if (!(r.scale > 0 && r.scale <= 1) || !(r.exponent > 0.5 && r.exponent <= 1))
      throw InputError({"", 0, 0, "--alpha"}, "'" + text + "': poly:A,W needs 0 < A <= 1 and 0.5 < W <= 1");
    return r;
  }
  throw InputError({"", 0, 0, "--alpha"},
                   "unknown learning rate '" + text + "' (expected visits, constant:A or poly:A,W)");
}

std::string LearningRate::name() const {
  switch (kind) {
    case Kind::kVisits:
      return "visits";
    case Kind::kConstant:
      return "constant:" + short_number(scale);
    case Kind::kPolynomial:
      return "poly:" + short_number(scale) + "," + short_number(exponent);
  }
  return "?";
}

}  // namespace nashgrid
