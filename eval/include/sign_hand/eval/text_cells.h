// The cells of the evaluation's plain-text and Markdown tables: one number printf-formatted, a
// string right-aligned to a column width.
#pragma once

#include <cstddef>
#include <string>

namespace sign_hand::eval {

// `format` is a printf format with one double conversion, e.g. "%.2f".
std::string fmt(const char* format, double value);

// `s` right-aligned in `width` columns; a longer `s` is returned whole.
std::string pad(const std::string& s, std::size_t width);

}  // namespace sign_hand::eval
