// Name checks shared by the two recording sessions (private to core/src/record).
#pragma once

#include <set>
#include <stdexcept>
#include <string>
#include <vector>

namespace sign_hand::core::detail {

// A name that can go into a frame file's subject/label/position column and a class list.
inline void checkName(const std::string& field, const std::string& name) {
  if (name.empty()) throw std::invalid_argument(field + ": empty name");
  if (name.find_first_of(", \t\r\n") != std::string::npos)
    throw std::invalid_argument(field + ": '" + name + "' contains a comma or whitespace");
}

inline void checkNames(const std::string& field, const std::vector<std::string>& names) {
  if (names.empty()) throw std::invalid_argument(field + ": no names given");
  std::set<std::string> seen;
  for (const std::string& n : names) {
    checkName(field, n);
    if (!seen.insert(n).second)
      throw std::invalid_argument(field + ": '" + n + "' is listed twice");
  }
}

inline void checkFraction(const std::string& field, double v) {
  if (!(v >= 0.0 && v <= 1.0))
    throw std::invalid_argument(field + ": " + std::to_string(v) + " is not a fraction in [0, 1]");
}

inline std::string percent(double fraction) {
  return std::to_string(static_cast<int>(fraction * 100.0 + 0.5)) + " %";
}

}  // namespace sign_hand::core::detail
