#include "nashgrid/core/error.h"

#include "nashgrid/core/text.h"

namespace nashgrid {

std::string format_location(const SourceLocation& where) {
  std::string out = where.file;
  if (where.line > 0) {
    out += ":" + std::to_string(where.line);
    if (where.column > 0) out += ":" + std::to_string(where.column);
  }
  if (!where.field.empty()) {
    if (!out.empty()) out += ": ";
    out += "field '" + where.field + "'";
  }
  return out;
}

static std::string compose(const SourceLocation& where, const std::string& what) {
  std::string loc = format_location(where);
  return loc.empty() ? what : loc + ": " + what;
}

// Control bytes of the input quoted in a message (ESC, NUL, newlines) are escaped here, once:
// a NUL used to cut what() short, and raw ESC sequences reached the terminal.
InputError::InputError(SourceLocation where, const std::string& what)
    : Error(escape_control(compose(where, what))),
      where_(std::move(where)),
      what_only_(escape_control(what)) {}

}  // namespace nashgrid
