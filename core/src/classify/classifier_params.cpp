#include "sign_hand/classify/classifier_params.h"

#include <cmath>
#include <sstream>
#include <stdexcept>

#include "sign_hand/classify/model_file.h"

namespace sign_hand::core {

void ClassifierParams::set(const std::string& key, double value) {
  values[key] = formatModelNumber(value);
}

std::string ClassifierParams::text(const std::string& key, const std::string& fallback) const {
  const auto it = values.find(key);
  return it == values.end() ? fallback : it->second;
}

double ClassifierParams::number(const std::string& key, double fallback) const {
  const auto it = values.find(key);
  if (it == values.end()) return fallback;
  double v = 0.0;
  if (!parseModelNumber(it->second, &v))
    throw std::invalid_argument("parameter '" + key + "': '" + it->second +
                                "' is not a finite number");
  return v;
}

long long ClassifierParams::integer(const std::string& key, long long fallback) const {
  const auto it = values.find(key);
  if (it == values.end()) return fallback;
  const double v = number(key, 0.0);
  if (v != std::floor(v) || std::fabs(v) > 9e15)
    throw std::invalid_argument("parameter '" + key + "': '" + it->second + "' is not an integer");
  return static_cast<long long>(v);
}

bool ClassifierParams::flag(const std::string& key, bool fallback) const {
  const auto it = values.find(key);
  if (it == values.end()) return fallback;
  const std::string& v = it->second;
  if (v == "1" || v == "true" || v == "yes" || v == "on") return true;
  if (v == "0" || v == "false" || v == "no" || v == "off") return false;
  throw std::invalid_argument("parameter '" + key + "': '" + v + "' is not 0/1/true/false");
}

ClassifierParams ClassifierParams::parse(const std::string& list) {
  ClassifierParams p;
  std::stringstream in(list);
  std::string item;
  while (std::getline(in, item, ',')) {
    if (item.empty()) continue;
    const std::size_t eq = item.find('=');
    if (eq == std::string::npos || eq == 0)
      throw std::invalid_argument("classifier parameter '" + item + "' is not key=value");
    p.values[item.substr(0, eq)] = item.substr(eq + 1);
  }
  return p;
}

std::string ClassifierParams::str() const {
  std::string s;
  for (const auto& [key, value] : values) s += (s.empty() ? "" : ",") + key + "=" + value;
  return s;
}

}  // namespace sign_hand::core
