// The classifier interface's shared pieces. The model loader is the classifier registry's
// (sign_hand/classifiers/classifier_registry.h).
#include "sign_hand/classify/posture_classifier.h"

#include <cmath>
#include <stdexcept>

#include "sign_hand/data/posture_dataset.h"

namespace sign_hand::core {

void PostureClassifier::setRejectionThreshold(double threshold) {
  if (!(threshold >= 0.0 && threshold <= 1.0))
    throw std::invalid_argument("rejection threshold must be within [0, 1]");
  rejection_threshold_ = threshold;
}

void checkPostureTrainingData(const PostureDataset& data, const std::string& who,
                              std::size_t min_per_class) {
  constexpr int kMaxDimension = 1024;
  if (data.size() == 0) throw std::invalid_argument(who + ": the dataset is empty");
  if (data.dimension <= 0 || data.dimension > kMaxDimension)
    throw std::invalid_argument(who + ": feature dimension " + std::to_string(data.dimension) +
                                " unsupported");
  if (data.features.size() != data.size() * static_cast<std::size_t>(data.dimension))
    throw std::invalid_argument(who + ": feature matrix size does not match rows x dimension");
  const int classes = static_cast<int>(data.class_names.size());
  if (classes < 2 || classes > kMaxPostureClasses)
    throw std::invalid_argument(who + ": " + std::to_string(classes) + " classes; 2.." +
                                std::to_string(kMaxPostureClasses) + " supported");
  for (int l : data.labels)
    if (l < 0 || l >= classes)
      throw std::invalid_argument(who + ": label index " + std::to_string(l) + " out of range");
  for (double v : data.features)
    if (!std::isfinite(v)) throw std::invalid_argument(who + ": non-finite feature value");
  const std::vector<std::size_t> counts = data.classCounts();
  std::string few;
  for (int c = 0; c < classes; ++c)
    if (counts[c] < min_per_class) few += (few.empty() ? "" : ", ") + data.class_names[c];
  if (!few.empty())
    throw std::invalid_argument(who + ": fewer than " + std::to_string(min_per_class) +
                                " rows for class(es) " + few);
}

}  // namespace sign_hand::core

namespace sign_hand::core {

PostureDataset skipSparseClasses(const PostureDataset& data, std::size_t min_rows,
                                 const std::string& who, std::vector<std::string>* skipped) {
  const std::vector<std::size_t> counts = data.classCounts();
  std::vector<int> renumber(counts.size(), -1);
  PostureDataset out;
  out.feature_name = data.feature_name;
  out.feature_units = data.feature_units;
  out.dimension = data.dimension;
  for (std::size_t c = 0; c < counts.size(); ++c) {
    if (counts[c] >= min_rows) {
      renumber[c] = static_cast<int>(out.class_names.size());
      out.class_names.push_back(data.class_names[c]);
    } else if (skipped) {
      skipped->push_back("class " + data.class_names[c] + " skipped: " + std::to_string(counts[c]) +
                         (counts[c] == 1 ? " row" : " rows") + ", " + who + " needs at least " +
                         std::to_string(min_rows));
    }
  }
  for (std::size_t i = 0; i < data.size(); ++i) {
    const int l = data.labels[i];
    if (l < 0 || static_cast<std::size_t>(l) >= renumber.size() || renumber[l] < 0) continue;
    out.add(data.row(i), renumber[l], i < data.subjects.size() ? data.subjects[i] : "");
  }
  return out;
}

}  // namespace sign_hand::core
