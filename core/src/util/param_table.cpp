#include "sign_hand/util/param_table.h"

#include <cmath>
#include <memory>
#include <sstream>
#include <stdexcept>
#include <type_traits>

#include "sign_hand/util/number_text.h"

namespace sign_hand::core {
namespace {

// The value as a number, for the numeric checks; false for strings and booleans.
bool asNumber(const ParamValue& v, double* out) {
  if (const int* i = std::get_if<int>(&v)) {
    *out = *i;
    return true;
  }
  if (const double* d = std::get_if<double>(&v)) {
    *out = *d;
    return true;
  }
  return false;
}

WordList splitWords(const std::string& text) {
  WordList out;
  std::istringstream in(text);
  for (std::string w; in >> w;) out.push_back(w);
  return out;
}

// Shortest round-trip text, locale-independent ("0.01", "50", "1e-05").
std::string number(double v) { return formatDouble(v); }

ParamCheck numeric(std::function<bool(double)> ok, std::string rule) {
  return [ok = std::move(ok), rule = std::move(rule)](const ParamValue& v) -> std::string {
    double x = 0.0;
    if (!asNumber(v, &x)) return "must be a number";
    return std::isfinite(x) && ok(x) ? "" : rule;
  };
}

}  // namespace

ParamValue ParamSpec::value() const {
  return std::visit([](auto* f) { return ParamValue(*f); }, field);
}

void ParamSpec::set(const ParamValue& v) {
  std::visit(
      [&](auto* f) {
        using T = std::remove_pointer_t<decltype(f)>;
        if (const T* same = std::get_if<T>(&v)) {
          *f = *same;
          return;
        }
        if constexpr (std::is_same_v<T, double>) {
          if (const int* i = std::get_if<int>(&v)) {
            *f = *i;
            return;
          }
        }
        if constexpr (std::is_same_v<T, WordList>) {  // "0 1 2" -> {0, 1, 2}
          if (const std::string* text = std::get_if<std::string>(&v)) {
            *f = splitWords(*text);
            return;
          }
        }
        throw std::invalid_argument("~" + name + ": " + formatParamValue(v) +
                                    " is not of the parameter's type");
      },
      field);
}

std::string ParamSpec::why() const { return check ? check(value()) : std::string(); }

ParamTable& ParamTable::addSpec(ParamSpec spec) {
  if (find(spec.name)) throw std::logic_error("parameter ~" + spec.name + " is listed twice");
  specs_.push_back(std::move(spec));
  return *this;
}

ParamTable& ParamTable::addRule(std::function<std::string()> rule) {
  rules_.push_back(std::move(rule));
  return *this;
}

ParamTable& ParamTable::allowNamespace(const std::string& name, const std::string&) {
  namespaces_.push_back(name);
  return *this;
}

const ParamSpec* ParamTable::find(const std::string& name) const {
  for (const ParamSpec& s : specs_)
    if (s.name == name) return &s;
  return nullptr;
}

ParamSpec* ParamTable::find(const std::string& name) {
  for (ParamSpec& s : specs_)
    if (s.name == name) return &s;
  return nullptr;
}

bool ParamTable::knows(const std::string& name) const {
  if (find(name)) return true;
  const std::string first = name.substr(0, name.find('/'));
  for (const std::string& ns : namespaces_)
    if (ns == first) return true;
  return false;
}

std::vector<std::string> ParamTable::validate() const {
  std::vector<std::string> out;
  for (const ParamSpec& s : specs_) {
    const std::string why = s.why();
    if (!why.empty())
      out.push_back("~" + s.name + " = " + formatParamValue(s.value()) + ": " + why);
  }
  if (out.empty())  // rules compare valid values only
    for (const auto& rule : rules_) {
      const std::string why = rule();
      if (!why.empty()) out.push_back(why);
    }
  return out;
}

std::vector<std::string> ParamTable::restoreInvalid() {
  std::vector<std::string> out;
  for (ParamSpec& s : specs_) {
    const std::string why = s.why();
    if (why.empty()) continue;
    out.push_back("~" + s.name + " = " + formatParamValue(s.value()) + ": " + why + "; using " +
                  formatParamValue(s.default_value));
    s.set(s.default_value);
  }
  return out;
}

std::string formatParamValue(const ParamValue& value) {
  if (const bool* b = std::get_if<bool>(&value)) return *b ? "true" : "false";
  if (const int* i = std::get_if<int>(&value)) return std::to_string(*i);
  if (const double* d = std::get_if<double>(&value)) return number(*d);
  if (const WordList* l = std::get_if<WordList>(&value)) {
    std::string all;
    for (const std::string& w : *l) all += (all.empty() ? "" : " ") + w;
    return all.empty() ? "\"\"" : all;
  }
  const std::string& s = std::get<std::string>(value);
  return s.empty() ? "\"\"" : s;
}

bool sameParamValue(const ParamValue& a, const ParamValue& b) {
  double x = 0.0, y = 0.0;
  if (asNumber(a, &x) && asNumber(b, &y)) return x == y;
  return a == b;
}

ParamCheck positive() {
  return numeric([](double x) { return x > 0.0; }, "must be > 0");
}

ParamCheck nonNegative() {
  return numeric([](double x) { return x >= 0.0; }, "must be >= 0");
}

ParamCheck atLeast(double min) {
  return numeric([min](double x) { return x >= min; }, "must be >= " + number(min));
}

ParamCheck inRange(double min, double max) {
  return numeric([min, max](double x) { return x >= min && x <= max; },
                 "must be within [" + number(min) + ", " + number(max) + "]");
}

ParamCheck negativeOrInRange(double min, double max) {
  return numeric([min, max](double x) { return x < 0.0 || (x >= min && x <= max); },
                 "must be < 0 (unset) or within [" + number(min) + ", " + number(max) + "]");
}

ParamCheck notEmpty() {
  return [](const ParamValue& v) -> std::string {
    const std::string* s = std::get_if<std::string>(&v);
    return s && !s->empty() ? "" : "must not be empty";
  };
}

ParamCheck oneOf(std::initializer_list<const char*> words) {
  std::vector<std::string> list(words.begin(), words.end());
  return [list](const ParamValue& v) -> std::string {
    const std::string* s = std::get_if<std::string>(&v);
    std::string all;
    for (const std::string& w : list) {
      if (s && *s == w) return "";
      all += (all.empty() ? "" : ", ") + w;
    }
    return "must be one of " + all;
  };
}

}  // namespace sign_hand::core
