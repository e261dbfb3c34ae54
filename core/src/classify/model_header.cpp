#include "sign_hand/classify/model_header.h"

#include <set>
#include <sstream>
#include <stdexcept>
#include <utility>

namespace sign_hand::core {

void writeModelHeader(ModelFileWriter& w, const ModelHeader& h) {
  w.beginSection("model");
  w.add("type", h.type);
  w.beginSection("feature");
  w.add("name", h.feature_name);
  w.addInteger("dimension", h.feature_dimension);
  if (!h.feature_units.empty()) w.add("units", h.feature_units);
  w.beginSection("classes");
  w.addInteger("count", static_cast<long long>(h.class_names.size()));
  w.add("names", h.class_names);
}

ModelHeader readModelHeader(const ModelFileReader& file, const std::string& expected_type,
                            const ModelHeaderLimits& limits, const ModelExpectation& expect) {
  ModelHeader h;
  const ModelSection& model = file.section("model");
  h.type = model.word("type");
  if (h.type != expected_type)
    model.fail(model.entry("type").line, "model type '" + h.type + "' is not " + expected_type);

  const ModelSection& feature = file.section("feature");
  h.feature_name = feature.word("name");
  h.feature_dimension = static_cast<int>(feature.integer("dimension", 1, limits.max_dimension));
  if (limits.units_required || feature.has("units")) h.feature_units = feature.word("units");

  const ModelSection& classes = file.section("classes");
  const int count = static_cast<int>(classes.integer("count", 2, limits.max_classes));
  h.class_names = classes.words("names");
  if (static_cast<int>(h.class_names.size()) != count)
    classes.fail(classes.entry("names").line, "count is " + std::to_string(count) + " but " +
                                                  std::to_string(h.class_names.size()) +
                                                  " names are listed");
  if (std::set<std::string>(h.class_names.begin(), h.class_names.end()).size() !=
      h.class_names.size())
    classes.fail(classes.entry("names").line, "a class name is listed twice");

  if (!expect.feature_name.empty() && expect.feature_name != h.feature_name)
    feature.fail(feature.entry("name").line, "model was trained on feature '" + h.feature_name +
                                                 "', expected '" + expect.feature_name + "'");
  if (expect.feature_dimension > 0 && expect.feature_dimension != h.feature_dimension)
    feature.fail(feature.entry("dimension").line,
                 "model feature dimension " + std::to_string(h.feature_dimension) + ", expected " +
                     std::to_string(expect.feature_dimension));
  if (expect.class_count > 0 && expect.class_count != count)
    classes.fail(classes.entry("count").line, "model has " + std::to_string(count) +
                                                  " classes, expected " +
                                                  std::to_string(expect.class_count));
  if (!expect.class_names.empty() && expect.class_names != h.class_names) {
    std::string want;
    for (const std::string& n : expect.class_names) want += (want.empty() ? "" : " ") + n;
    classes.fail(classes.entry("names").line,
                 "model classes differ from the expected '" + want + "'");
  }
  return h;
}

void writeScalingSection(ModelFileWriter& w, const FeatureScaling& scaling) {
  w.beginSection("scaling");
  w.addNumber("lower", FeatureScaling::kLower);
  w.addNumber("upper", FeatureScaling::kUpper);
  w.addNumbers("min", scaling.min());
  w.addNumbers("max", scaling.max());
}

FeatureScaling readScalingSection(const ModelFileReader& file, int dimension) {
  const ModelSection& scaling = file.section("scaling");
  if (scaling.number("lower") != FeatureScaling::kLower ||
      scaling.number("upper") != FeatureScaling::kUpper)
    scaling.fail(scaling.line(), "only scaling to [-1, 1] is supported");
  std::vector<double> min = scaling.numbers("min", dimension);
  std::vector<double> max = scaling.numbers("max", dimension);
  for (int d = 0; d < dimension; ++d)
    if (min[d] > max[d])
      scaling.fail(scaling.entry("max").line, "max < min for feature " + std::to_string(d + 1));
  try {
    return FeatureScaling(std::move(min), std::move(max));
  } catch (const std::invalid_argument& e) {
    scaling.fail(scaling.line(), e.what());
  }
}

void writeRejectionSection(ModelFileWriter& w, double threshold) {
  w.beginSection("rejection");
  w.addNumber("threshold", threshold);
}

double readRejectionThreshold(const ModelFileReader& file) {
  const ModelSection& rejection = file.section("rejection");
  const double threshold = rejection.number("threshold");
  if (threshold < 0.0 || threshold > 1.0)
    rejection.fail(rejection.entry("threshold").line, "threshold must be within [0, 1]");
  return threshold;
}

void writeRejectionCalibration(ModelFileWriter& w, const RejectionCalibration& c) {
  w.add("method", c.calibrated() ? "calibrated" : "fixed");
  if (!c.calibrated()) return;
  w.addNumber("target_frr", c.target_frr);
  w.addNumber("heldout_frr", c.heldout_frr);
  std::vector<std::string> words;
  std::istringstream in(c.validation);
  for (std::string word; in >> word;) words.push_back(word);
  if (!words.empty()) w.add("validation", words);
}

RejectionCalibration readRejectionCalibration(const ModelFileReader& file) {
  const ModelSection& rejection = file.section("rejection");
  RejectionCalibration c;
  if (!rejection.has("method")) return c;
  c.method = rejection.word("method");
  if (c.method != "calibrated" && c.method != "fixed")
    rejection.fail(rejection.entry("method").line,
                   "method '" + c.method + "' unknown (known: calibrated, fixed)");
  if (!c.calibrated()) return c;
  for (const char* key : {"target_frr", "heldout_frr"}) {
    const double v = rejection.number(key);
    if (v < 0.0 || v > 1.0)
      rejection.fail(rejection.entry(key).line, std::string(key) + " must be within [0, 1]");
    (std::string(key) == "target_frr" ? c.target_frr : c.heldout_frr) = v;
  }
  if (rejection.has("validation")) {
    for (const std::string& word : rejection.words("validation"))
      c.validation += (c.validation.empty() ? "" : " ") + word;
  }
  return c;
}

}  // namespace sign_hand::core
