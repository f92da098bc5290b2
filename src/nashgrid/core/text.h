// Text checks shared by the input readers: UTF-8 validity (RFC 3629: no overlong forms, no
// surrogates, nothing above U+10FFFF), the line and column of a byte offset, and escaping of
// input bytes before they are echoed in a message (so an ESC sequence or a NUL from a file
// cannot drive the user's terminal).
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <string_view>

namespace nashgrid {

// The offset of the first byte that does not start or continue a valid UTF-8 sequence.
std::optional<std::size_t> first_invalid_utf8(std::string_view text);

// 1-based line and column (in characters, a UTF-8 sequence counting as one) of a byte offset.
struct LineColumn {
  int line = 1;
  int column = 1;
};
LineColumn line_column(std::string_view text, std::size_t offset);

// Control bytes (below 0x20, and 0x7f) as \n, \r, \t or \xNN; the rest unchanged.
std::string escape_control(std::string_view text);

}  // namespace nashgrid
