#include "sign_hand/classify/classifier_factory.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

#include "sign_hand/classify/anbc_classifier.h"
#include "sign_hand/classify/knn_classifier.h"
#include "sign_hand/classify/model_file.h"
#include "sign_hand/classify/svm_classifier.h"

namespace sign_hand::core {
namespace {

std::string join(const std::vector<std::string>& v) {
  std::string s;
  for (const std::string& x : v) s += (s.empty() ? "" : ", ") + x;
  return s;
}

void checkKeys(const std::string& name, const ClassifierParams& params) {
  const std::vector<std::string> known = postureClassifierParamKeys(name);
  for (const auto& [key, value] : params.values)
    if (std::find(known.begin(), known.end(), key) == known.end())
      throw std::invalid_argument(name + ": unknown parameter '" + key + "' (known: " +
                                  join(known) + ")");
}

int intIn(const ClassifierParams& p, const std::string& key, long long fallback, long long lo,
          long long hi) {
  const long long v = p.integer(key, fallback);
  if (v < lo || v > hi)
    throw std::invalid_argument("parameter '" + key + "' = " + std::to_string(v) +
                                " is outside [" + std::to_string(lo) + ", " +
                                std::to_string(hi) + "]");
  return static_cast<int>(v);
}

}  // namespace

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
    throw std::invalid_argument("parameter '" + key + "': '" + it->second +
                                "' is not an integer");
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

std::vector<std::string> postureClassifierNames() { return {"svm", "knn", "anbc"}; }

std::vector<std::string> postureClassifierParamKeys(const std::string& name) {
  if (name == "svm") return {"C", "kernel", "reject", "seed"};
  if (name == "knn") return {"k", "null_coeff", "null_rejection", "reject", "scaling"};
  if (name == "anbc")
    return {"adapt_every", "buffer", "gamma", "null_rejection", "reject", "scaling"};
  throw std::invalid_argument("unknown classifier '" + name + "' (known: " +
                              join(postureClassifierNames()) + ")");
}

std::unique_ptr<PostureClassifier> makePostureClassifier(const std::string& name,
                                                         const ClassifierParams& params) {
  checkKeys(name, params);  // also rejects an unknown name
  if (name == "svm") {
    SvmTrainingOptions o;
    const std::string kernel = params.text("kernel", "linear");
    if (kernel != "linear")
      throw std::invalid_argument("svm: kernel '" + kernel +
                                  "' unsupported (only 'linear': the thesis' kernel, which "
                                  "the allocation-free prediction path relies on)");
    o.C = params.number("C", o.C);
    o.rejection_threshold = params.number("reject", o.rejection_threshold);
    o.seed = static_cast<unsigned>(intIn(params, "seed", o.seed, 0, 0x7fffffff));
    return std::make_unique<SvmPostureClassifier>(o);
  }
  if (name == "knn") {
    KnnOptions o;
    o.k = intIn(params, "k", o.k, 1, kKnnMaxK);
    o.scaling = params.flag("scaling", o.scaling);
    o.null_rejection = params.flag("null_rejection", o.null_rejection);
    o.null_coeff = params.number("null_coeff", o.null_coeff);
    o.rejection_threshold = params.number("reject", o.rejection_threshold);
    return std::make_unique<KnnClassifier>(o);
  }
  AnbcOptions o;
  o.gamma = params.number("gamma", o.gamma);
  o.null_rejection = params.flag("null_rejection", o.null_rejection);
  o.scaling = params.flag("scaling", o.scaling);
  o.buffer_size = intIn(params, "buffer", o.buffer_size, 0, 1 << 24);
  o.adapt_every = intIn(params, "adapt_every", o.adapt_every, 0, 1 << 24);
  o.rejection_threshold = params.number("reject", o.rejection_threshold);
  return std::make_unique<AnbcClassifier>(o);
}

}  // namespace sign_hand::core
