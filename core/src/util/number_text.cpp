#include "sign_hand/util/number_text.h"

#include <locale.h>
#include <cerrno>
#include <clocale>
#include <cmath>
#include <cstdio>
#include <cstdlib>

namespace sign_hand::core {
namespace {

// One "C" locale for the process, made on first use (newlocale is thread-safe, and the
// function-local static is initialised once).
locale_t cLocale() {
  static const locale_t c = newlocale(LC_ALL_MASK, "C", static_cast<locale_t>(nullptr));
  return c;
}

// strtod in the "C" locale over a NUL-terminated copy; *end_ok tells whether all was used.
double strtodC(const char* text, bool* all_used, bool* overflow) {
  char* end = nullptr;
  errno = 0;
  const double v = strtod_l(text, &end, cLocale());
  *all_used = end != text && *end == '\0';
  *overflow = errno == ERANGE && std::isinf(v);
  return v;
}

bool isDigit(char c) { return c >= '0' && c <= '9'; }

// printf writes LC_NUMERIC's decimal point: anything that is not part of the "C" syntax
// (digits, sign, exponent, inf/nan letters) can only be that point.
void cDecimalPoint(char* text) {
  for (char* p = text; *p; ++p) {
    const char c = *p;
    const bool c_syntax = isDigit(c) || c == '-' || c == '+' || c == 'e' || c == 'E' || c == 'i' ||
                          c == 'n' || c == 'f' || c == 'a';
    if (!c_syntax) *p = '.';
  }
}

std::string printfNumber(const char* format, int precision, double value) {
  char buf[400];  // %.*f of 1e308 has 309 integer digits
  std::snprintf(buf, sizeof buf, format, precision, value);
  cDecimalPoint(buf);
  return buf;
}

}  // namespace

std::string formatDouble(double value) {
  if (std::isnan(value)) return std::signbit(value) ? "-nan" : "nan";
  if (std::isinf(value)) return value < 0 ? "-inf" : "inf";

  // The shortest round-trip digit string has at most 17 digits. Correct rounding to 15
  // significant digits yields it (padded with zeros) whenever it has 15 or fewer, because a
  // double's half-ulp is far below half a unit in the 15th digit; 16 and 17 cover the rest.
  // Subnormals carry fewer significant bits, so for them every length is tried from one up.
  char sci[40];
  int digits = std::fpclassify(value) == FP_SUBNORMAL ? 1 : 15;
  for (; digits <= 17; ++digits) {
    std::snprintf(sci, sizeof sci, "%.*e", digits - 1, value);
    cDecimalPoint(sci);  // before reading it back in the "C" locale
    bool all = false, overflow = false;
    if (strtodC(sci, &all, &overflow) == value) break;
  }

  // Split "-d.ddddde+XX" into its sign, digit string (trailing zeros dropped) and exponent.
  const char* p = sci;
  const bool negative = *p == '-';
  if (negative) ++p;
  std::string d;
  for (; *p && *p != 'e'; ++p)
    if (isDigit(*p)) d += *p;
  const int exponent = *p == 'e' ? std::atoi(p + 1) : 0;
  while (d.size() > 1 && d.back() == '0') d.pop_back();
  const int n = static_cast<int>(d.size());

  // Scientific, as printf's %e writes it: d[.ddd]e±XX with at least two exponent digits.
  std::string scientific = d.substr(0, 1);
  if (n > 1) scientific += "." + d.substr(1);
  char exp_text[16];
  std::snprintf(exp_text, sizeof exp_text, "e%c%02d", exponent < 0 ? '-' : '+', std::abs(exponent));
  scientific += exp_text;

  // Fixed: the digits with the point placed by the exponent, zeros filling either side.
  std::string fixed;
  if (exponent >= 0) {
    if (n <= exponent + 1) {
      // An integer: to_chars writes its exact digits (73076382404110368, not ...370), which
      // are as many as the shortest digits padded with zeros.
      fixed = printfNumber("%.*f", 0, std::fabs(value));
    } else {
      fixed = d.substr(0, static_cast<std::size_t>(exponent + 1)) + "." +
              d.substr(static_cast<std::size_t>(exponent + 1));
    }
  } else {
    fixed = "0." + std::string(static_cast<std::size_t>(-exponent - 1), '0') + d;
  }
  const std::string& body = fixed.size() <= scientific.size() ? fixed : scientific;
  return negative ? "-" + body : body;
}

std::string formatSignificant(double value, int digits) {
  return printfNumber("%.*g", digits, value);
}

std::string formatFixed(double value, int decimals) {
  return printfNumber("%.*f", decimals, value);
}

bool parseDouble(std::string_view text, double* value) {
  if (text.empty()) return false;
  // The from_chars syntax: strtod also takes whitespace, '+' and hexadecimal, so refuse those.
  std::size_t i = text[0] == '-' ? 1 : 0;
  if (i >= text.size()) return false;
  const char first = text[i];
  if (!isDigit(first) && first != '.' && first != 'i' && first != 'I' && first != 'n' &&
      first != 'N')
    return false;
  if (first == '0' && i + 1 < text.size() && (text[i + 1] == 'x' || text[i + 1] == 'X'))
    return false;
  for (char c : text)
    if (c == '\0') return false;

  char small[64];
  std::string large;
  const char* z = nullptr;
  if (text.size() < sizeof small) {
    text.copy(small, text.size());
    small[text.size()] = '\0';
    z = small;
  } else {
    large.assign(text);
    z = large.c_str();
  }
  bool all = false, overflow = false;
  const double v = strtodC(z, &all, &overflow);
  if (!all || overflow) return false;
  *value = v;
  return true;
}

}  // namespace sign_hand::core
