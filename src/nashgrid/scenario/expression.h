// Exact arithmetic expressions in scenario files: rational literals ("1/3", "0.25", "2"),
// parameter names, + - * /, unary minus and parentheses, evaluated in GMP rationals so that
// "1 - 2*p" with p = 1/3 is exactly 1/3. A small recursive-descent parser.
#pragma once

#include <map>
#include <string>
#include <string_view>

#include "nashgrid/core/error.h"
#include "nashgrid/core/rational.h"

namespace nashgrid {

// Parentheses and unary signs nest at most this deep (an InputError beyond).
inline constexpr int kMaxExpressionDepth = 200;

// Evaluates `text`; names resolve through `names`. On a syntax error, an unknown name or a
// division by zero throws InputError at `where`, its column moved to the offending character
// (where.column is the column of the text's first character; 0 keeps it unknown).
Rational evaluate_expression(std::string_view text, const std::map<std::string, Rational>& names,
                             const SourceLocation& where);

}  // namespace nashgrid
