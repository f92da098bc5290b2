// Grids that place robots with letters: OpenSpiel's `pathfinding` game grid strings (its
// `grid` parameter: '.' free, '*' wall, lowercase letters the players' starts, uppercase their
// destinations, rows separated by newlines) and POGEMA maps ('.' free, '#' obstacle, 'a'-'z'
// agents' starts, 'A'-'Z' their targets, rows separated by whitespace). Both become square
// maps whose robots are the letters in alphabetical order. See docs/scenarios.md.
#pragma once

#include <string_view>

#include "nashgrid/scenario/grid_import.h"

namespace nashgrid {

enum class LetterGridFormat { kOpenSpiel, kPogema };

// Reads a grid; throws InputError naming the line and column of the first problem (an unknown
// character, rows of different lengths, a start without its goal, a letter used twice, ...).
ImportedGrid read_letter_grid(std::string_view text, LetterGridFormat format, const TextOrigin& origin);

}  // namespace nashgrid
