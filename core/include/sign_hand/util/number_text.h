// Numbers as text, the same on every toolchain and in every locale.
//
// Model, frame and GRT files must read back bit for bit what was written, whatever the locale
// of the process (a lab PC in de_DE writes "0,5" with plain printf) and whatever the compiler:
// floating-point std::to_chars/std::from_chars need libstdc++ 11, and ROS Noetic's Ubuntu 20.04
// has GCC 9. These two functions give std::to_chars' shortest round-trip text (byte for byte:
// the gtest compares them where the standard library has it) and a whole-word parse in the
// "C" locale.
#pragma once

#include <string>
#include <string_view>

namespace sign_hand::core {

// The shortest text that reads back to exactly `value`, formatted as std::to_chars(double)
// does: fixed or scientific notation, whichever is shorter (fixed on a tie), "inf", "-inf",
// "nan" or "-nan" for the non-finite values.
std::string formatDouble(double value);

// printf's "%.*g" and "%.*f", but always with a '.' as the decimal point, whatever LC_NUMERIC
// says (frame files are comma-separated, so "0,5" would split a column).
std::string formatSignificant(double value, int digits);
std::string formatFixed(double value, int decimals);

// Parses all of `text` as a double in the "C" locale, with the syntax std::from_chars accepts
// (an optional '-', decimal digits with an optional point and exponent, or inf/infinity/nan;
// no leading whitespace, no '+', no hexadecimal). False, leaving *value untouched, for
// anything else, trailing characters included, and for a magnitude beyond the double range.
// Callers that refuse non-finite values check std::isfinite themselves.
bool parseDouble(std::string_view text, double* value);

}  // namespace sign_hand::core
