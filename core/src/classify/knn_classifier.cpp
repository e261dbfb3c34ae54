#include "sign_hand/classify/knn_classifier.h"

#include <cmath>
#include <limits>
#include <stdexcept>

#include "sign_hand/classify/model_file.h"
#include "sign_hand/classify/model_header.h"
#include "sign_hand/classify/model_rows.h"
#include "sign_hand/data/posture_dataset.h"

namespace sign_hand::core {
namespace {

constexpr int kMaxFeatureDimension = 1024;

struct Neighbour {
  double distance2;  // squared Euclidean distance
  int label;
};

bool allFinite(const double* x, int n) {
  for (int i = 0; i < n; ++i)
    if (!std::isfinite(x[i])) return false;
  return true;
}

}  // namespace

KnnClassifier::KnnClassifier(KnnOptions options) : options_(options) {
  if (options_.k < 1 || options_.k > kKnnMaxK)
    throw std::invalid_argument("k-NN: k must be within 1.." + std::to_string(kKnnMaxK));
  if (!(options_.null_coeff >= 0.0) || !std::isfinite(options_.null_coeff))
    throw std::invalid_argument("k-NN: null_coeff must be finite and >= 0");
  setRejectionThreshold(options_.rejection_threshold);
}

void KnnClassifier::train(const PostureDataset& data) {
  checkPostureTrainingData(data, "k-NN training");
  if (data.size() < static_cast<std::size_t>(options_.k))
    throw std::invalid_argument("k-NN training: " + std::to_string(data.size()) +
                                " rows, fewer than k = " + std::to_string(options_.k));
  class_names_ = data.class_names;
  feature_name_ = data.feature_name;
  feature_dimension_ = data.dimension;
  feature_units_ = data.feature_units.empty() ? "unknown" : data.feature_units;
  rows_ = data.features;
  labels_ = data.labels;
  scaled_rows_.clear();
  if (options_.scaling) {
    scaling_ = FeatureScaling::fit(rows_.data(), labels_.size(), feature_dimension_);
    scaled_rows_.resize(rows_.size());
    for (std::size_t i = 0; i < labels_.size(); ++i)
      scaling_.apply(rows_.data() + i * feature_dimension_,
                     scaled_rows_.data() + i * feature_dimension_);
  }
  null_mu_.clear();
  null_sigma_.clear();
  if (options_.null_rejection) computeNullStatistics();
  updateNullThresholds();
}

int KnnClassifier::vote(const double* query, long skip, double* votes, double* distance_sum) const {
  const int dim = feature_dimension_;
  const int k = options_.k;
  const std::vector<double>& rows = searchRows();
  const std::size_t n = labels_.size();

  // The k best so far, sorted by distance; a row replaces the worst only if strictly
  // nearer, and is inserted after equal distances, so ties keep the earlier row.
  Neighbour best[kKnnMaxK];
  int found = 0;
  double worst = std::numeric_limits<double>::infinity();
  const double* row = rows.data();
  for (std::size_t i = 0; i < n; ++i, row += dim) {
    if (static_cast<long>(i) == skip) continue;
    double d2 = 0.0;
    for (int j = 0; j < dim; ++j) {
      const double diff = row[j] - query[j];
      d2 += diff * diff;
    }
    if (found == k && !(d2 < worst)) continue;
    int pos = found < k ? found++ : k - 1;
    while (pos > 0 && best[pos - 1].distance2 > d2) {
      best[pos] = best[pos - 1];
      --pos;
    }
    best[pos] = Neighbour{d2, labels_[i]};
    if (found == k) worst = best[k - 1].distance2;
  }

  const int classes = classCount();
  for (int c = 0; c < classes; ++c) votes[c] = distance_sum[c] = 0.0;
  for (int i = 0; i < found; ++i) {
    votes[best[i].label] += 1.0;
    distance_sum[best[i].label] += std::sqrt(best[i].distance2);
  }
  int winner = 0;
  for (int c = 1; c < classes; ++c)
    if (votes[c] > votes[winner] ||
        (votes[c] == votes[winner] && distance_sum[c] < distance_sum[winner]))
      winner = c;
  return winner;
}

void KnnClassifier::computeNullStatistics() {
  const int classes = classCount();
  // Leave-one-out over the training rows: the mean distance of the winner's neighbours,
  // collected per winning class (as GRT collects it per predicted class).
  std::vector<double> sum(classes, 0.0), sum2(classes, 0.0), count(classes, 0.0);
  double all_sum = 0.0, all_sum2 = 0.0, all_n = 0.0;
  double votes[kMaxPostureClasses], dsum[kMaxPostureClasses];
  const std::vector<double>& rows = searchRows();
  for (std::size_t i = 0; i < labels_.size(); ++i) {
    const int w = vote(rows.data() + i * feature_dimension_, static_cast<long>(i), votes, dsum);
    if (votes[w] == 0.0) continue;  // a single training row: no neighbours
    const double d = dsum[w] / votes[w];
    sum[w] += d;
    sum2[w] += d * d;
    count[w] += 1.0;
    all_sum += d;
    all_sum2 += d * d;
    all_n += 1.0;
  }
  auto stats = [](double s, double s2, double n, double* mu, double* sigma) {
    *mu = n > 0 ? s / n : 0.0;
    *sigma = n > 1 ? std::sqrt(std::max(0.0, (s2 - n * *mu * *mu) / (n - 1.0))) : 0.0;
  };
  double all_mu = 0.0, all_sigma = 0.0;
  stats(all_sum, all_sum2, all_n, &all_mu, &all_sigma);
  null_mu_.assign(classes, all_mu);  // a class never predicted: the overall statistics
  null_sigma_.assign(classes, all_sigma);
  for (int c = 0; c < classes; ++c)
    if (count[c] >= 2) stats(sum[c], sum2[c], count[c], &null_mu_[c], &null_sigma_[c]);
}

void KnnClassifier::updateNullThresholds() {
  null_thresholds_.assign(classCount(), 0.0);
  if (!options_.null_rejection) return;
  for (int c = 0; c < classCount(); ++c)
    null_thresholds_[c] = null_mu_[c] + options_.null_coeff * null_sigma_[c];
}

void KnnClassifier::setNullRejection(bool on, double coeff) {
  if (!(coeff >= 0.0) || !std::isfinite(coeff))
    throw std::invalid_argument("k-NN: null_coeff must be finite and >= 0");
  options_.null_rejection = on;
  options_.null_coeff = coeff;
  if (!trained()) return;
  if (on && static_cast<int>(null_mu_.size()) != classCount()) computeNullStatistics();
  updateNullThresholds();
}

int KnnClassifier::voteUnscaled(const double* features, double* votes, double* distance_sum) const {
  double scaled[kMaxFeatureDimension];
  const double* query = features;
  if (options_.scaling) {
    scaling_.apply(features, scaled);
    query = scaled;
  }
  return vote(query, -1, votes, distance_sum);
}

Prediction KnnClassifier::classify(const double* features, double* winner_distance) const {
  Prediction p;
  p.class_count = classCount();
  if (winner_distance) *winner_distance = std::numeric_limits<double>::quiet_NaN();
  if (!allFinite(features, feature_dimension_)) return p;  // label -1, rejected
  double votes[kMaxPostureClasses], dsum[kMaxPostureClasses];
  const int w = voteUnscaled(features, votes, dsum);
  double total = 0.0;
  for (int c = 0; c < p.class_count; ++c) total += votes[c];
  for (int c = 0; c < p.class_count; ++c) p.probability[c] = votes[c] / total;
  p.label = w;
  p.confidence = p.probability[w];
  const double distance = dsum[w] / votes[w];
  if (winner_distance) *winner_distance = distance;
  p.rejected = !(p.confidence >= rejection_threshold_) ||
               (options_.null_rejection && distance > null_thresholds_[w]);
  return p;
}

Prediction KnnClassifier::predict(const double* features) const {
  return classify(features, nullptr);
}

Prediction KnnClassifier::predictWithDistance(const double* features,
                                              double* winner_distance) const {
  return classify(features, winner_distance);
}

int KnnClassifier::predictLabel(const double* features) const {
  if (!allFinite(features, feature_dimension_)) return -1;
  double votes[kMaxPostureClasses], dsum[kMaxPostureClasses];
  return voteUnscaled(features, votes, dsum);
}

void KnnClassifier::save(const std::string& path) const {
  if (!trained()) throw std::logic_error("k-NN: save() before train()");
  ModelFileWriter w({"sign_hand static posture model: k-nearest neighbours (thesis 4.4.2)",
                     "[rows] are the training rows: class index, then the feature values"});
  writeModelHeader(w, {kType, feature_name_, feature_dimension_, feature_units_, class_names_});
  w.beginSection("knn");
  w.addInteger("k", options_.k);
  w.add("distance", "euclidean");
  w.addInteger("scaling", options_.scaling ? 1 : 0);
  w.addInteger("null_rejection", options_.null_rejection ? 1 : 0);
  w.addNumber("null_coeff", options_.null_coeff);
  if (options_.scaling) writeScalingSection(w, scaling_);
  writeRejectionSection(w, rejection_threshold_);
  writeRejectionCalibration(w, rejection_calibration_);
  if (options_.null_rejection) {
    w.addNumbers("null_mu", null_mu_);
    w.addNumbers("null_sigma", null_sigma_);
  }
  writeTrainingRows(w, rows_, labels_, feature_dimension_);
  w.write(path);
}

std::unique_ptr<KnnClassifier> KnnClassifier::load(const std::string& path,
                                                   const ModelExpectation& expect) {
  return load(ModelFileReader::read(path, {"rows"}), expect);
}

std::unique_ptr<KnnClassifier> KnnClassifier::load(const ModelFileReader& file,
                                                   const ModelExpectation& expect) {
  ModelHeaderLimits limits;
  limits.max_dimension = kMaxFeatureDimension;
  limits.max_classes = kMaxPostureClasses;
  const ModelHeader header = readModelHeader(file, kType, limits, expect);
  const int dim = header.feature_dimension;
  const int classes = static_cast<int>(header.class_names.size());

  const ModelSection& knn = file.section("knn");
  KnnOptions options;
  options.k = static_cast<int>(knn.integer("k", 1, kKnnMaxK));
  if (knn.word("distance") != "euclidean")
    knn.fail(knn.entry("distance").line, "only the euclidean distance is supported");
  options.scaling = knn.integer("scaling", 0, 1) != 0;
  options.null_rejection = knn.integer("null_rejection", 0, 1) != 0;
  options.null_coeff = knn.number("null_coeff");
  if (options.null_coeff < 0.0) knn.fail(knn.entry("null_coeff").line, "null_coeff must be >= 0");

  const ModelSection& rejection = file.section("rejection");
  options.rejection_threshold = readRejectionThreshold(file);

  auto out = std::make_unique<KnnClassifier>(options);
  out->class_names_ = header.class_names;
  out->rejection_calibration_ = readRejectionCalibration(file);
  out->feature_name_ = header.feature_name;
  out->feature_dimension_ = dim;
  out->feature_units_ = header.feature_units.empty() ? "unknown" : header.feature_units;

  if (options.scaling) out->scaling_ = readScalingSection(file, dim);
  if (options.null_rejection) {
    out->null_mu_ = rejection.numbers("null_mu", classes);
    out->null_sigma_ = rejection.numbers("null_sigma", classes);
    for (int c = 0; c < classes; ++c)
      if (out->null_mu_[c] < 0.0 || out->null_sigma_[c] < 0.0)
        rejection.fail(rejection.entry("null_sigma").line, "null_mu and null_sigma must be >= 0");
  }
  out->updateNullThresholds();

  readTrainingRows(file, dim, header.class_names, options.k, 1, &out->rows_, &out->labels_);
  if (options.scaling) {
    out->scaled_rows_.resize(out->rows_.size());
    for (std::size_t i = 0; i < out->labels_.size(); ++i)
      out->scaling_.apply(out->rows_.data() + i * dim, out->scaled_rows_.data() + i * dim);
  }
  return out;
}

}  // namespace sign_hand::core
