// Builds a static-posture classifier by name with parameters given as text, so that tools
// (train, evaluate, the parameter search) select and tune classifiers without knowing their
// option structs.
//
//   names: "svm" (SvmPostureClassifier), "knn" (KnnClassifier), "anbc" (AnbcClassifier)
//   keys (all optional; defaults are the classifiers' own, i.e. the thesis'/GRT's):
//     all:  reject=P            confidence below which a prediction is rejected ([0, 1])
//     svm:  C=X  seed=N  kernel=linear   (only the linear kernel: the fast path folds w.x+b)
//     knn:  k=N  scaling=0|1  null_rejection=0|1  null_coeff=X
//     anbc: gamma=X  null_rejection=0|1  scaling=0|1  buffer=N  adapt_every=N
#pragma once

#include <map>
#include <memory>
#include <string>
#include <vector>

#include "sign_hand/classify/posture_classifier.h"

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

// The classifier names makePostureClassifier accepts.
std::vector<std::string> postureClassifierNames();
// Parameter keys a classifier accepts (including "reject").
std::vector<std::string> postureClassifierParamKeys(const std::string& name);

// Throws std::invalid_argument for an unknown name, an unknown key for that classifier
// ("knn: unknown parameter 'C' (known: k, null_coeff, ...)") or a bad value.
std::unique_ptr<PostureClassifier> makePostureClassifier(const std::string& name,
                                                         const ClassifierParams& params = {});

}  // namespace sign_hand::core
