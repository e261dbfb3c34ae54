// Classifier parameters as text ("k=5,scaling=1"), so that tools (train, evaluate, the
// parameter search) select and tune classifiers without knowing their option structs. Which
// keys each classifier takes, their defaults and checks: the classifier registry
// (sign_hand/classifiers/classifier_registry.h).
#pragma once

#include <initializer_list>
#include <map>
#include <string>
#include <utility>

namespace sign_hand::core {

struct ClassifierParams {
  std::map<std::string, std::string> values;

  ClassifierParams() = default;
  ClassifierParams(std::initializer_list<std::pair<const std::string, std::string>> v)
      : values(v) {}
  void set(const std::string& key, const std::string& value) { values[key] = value; }
  void set(const std::string& key, double value);
  bool has(const std::string& key) const { return values.count(key) != 0; }
  // Typed reads; throw std::invalid_argument "parameter 'key': 'text' is not a number".
  double number(const std::string& key, double fallback) const;
  long long integer(const std::string& key, long long fallback) const;
  bool flag(const std::string& key, bool fallback) const;  // 0/1/true/false
  std::string text(const std::string& key, const std::string& fallback) const;
  // "k=5,scaling=1" -> {k: 5, scaling: 1}. Throws std::invalid_argument for an item
  // without '=' or with an empty key.
  static ClassifierParams parse(const std::string& list);
  // "k=5,scaling=1" (keys sorted), for logs and model provenance.
  std::string str() const;
};

}  // namespace sign_hand::core
