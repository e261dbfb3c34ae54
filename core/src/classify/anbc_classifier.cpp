#include "sign_hand/classify/anbc_classifier.h"

#include <algorithm>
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
constexpr double kLogSqrtTwoPi = 0.91893853320467274178;  // log(sqrt(2 pi))
// A zero deviation is floored to this fraction of the dimension's overall deviation.
constexpr double kSigmaFloorFraction = 1e-3;
constexpr double kSigmaFloorAbsolute = 1e-12;

bool allFinite(const double* x, int n) {
  for (int i = 0; i < n; ++i)
    if (!std::isfinite(x[i])) return false;
  return true;
}

void checkWeights(const std::vector<double>& w, int dim, const std::string& who) {
  if (static_cast<int>(w.size()) != dim)
    throw std::invalid_argument(who + ": " + std::to_string(w.size()) + " weights for " +
                                std::to_string(dim) + " dimensions");
  bool any = false;
  for (double v : w) {
    if (!std::isfinite(v) || v < 0.0)
      throw std::invalid_argument(who + ": weights must be finite and >= 0");
    any = any || v > 0.0;
  }
  if (!any) throw std::invalid_argument(who + ": at least one weight must be positive");
}

std::string classSection(int c) { return "class_" + std::to_string(c); }

}  // namespace

AnbcClassifier::AnbcClassifier(AnbcOptions options) : options_(options) {
  if (!(options_.gamma >= 0.0) || !std::isfinite(options_.gamma))
    throw std::invalid_argument("ANBC: gamma must be finite and >= 0");
  if (options_.buffer_size < 0 || options_.adapt_every < 0)
    throw std::invalid_argument("ANBC: buffer_size and adapt_every must be >= 0");
  setRejectionThreshold(options_.rejection_threshold);
}

void AnbcClassifier::train(const PostureDataset& input) {
  // The whole set first (labels, values, dimension), with no minimum per class: a sparse class
  // is skipped below, named, as the registry's minRowsPerClass and the tools promise.
  checkPostureTrainingData(input, "ANBC training", 0);
  skipped_.clear();
  const PostureDataset data = skipSparseClasses(input, kMinRowsPerClass, "anbc", &skipped_);
  if (data.class_names.size() < 2) {
    std::string why;
    for (const std::string& s : skipped_) why += "; " + s;
    throw std::invalid_argument("ANBC training: " + std::to_string(data.class_names.size()) +
                                " of " + std::to_string(input.class_names.size()) +
                                " classes have at least 2 rows, 2 needed" + why);
  }
  checkPostureTrainingData(data, "ANBC training", kMinRowsPerClass);
  const int classes = static_cast<int>(data.class_names.size());
  const bool keep_weights =
      static_cast<int>(weights_.size()) == classes && data.dimension == feature_dimension_;
  class_names_ = data.class_names;
  feature_name_ = data.feature_name;
  feature_dimension_ = data.dimension;
  feature_units_ = data.feature_units.empty() ? "unknown" : data.feature_units;
  train_rows_ = data.features;
  train_labels_ = data.labels;
  if (!keep_weights) weights_.assign(classes, std::vector<double>(feature_dimension_, 1.0));
  if (options_.scaling)
    scaling_ = FeatureScaling::fit(train_rows_.data(), train_labels_.size(), feature_dimension_);
  buffer_rows_.assign(static_cast<std::size_t>(options_.buffer_size) * feature_dimension_, 0.0);
  buffer_labels_.assign(options_.buffer_size, -1);
  buffer_next_ = buffer_count_ = since_adapt_ = 0;
  fit();
}

void AnbcClassifier::prepare(const double* features, double* scaled) const {
  if (options_.scaling)
    scaling_.apply(features, scaled);
  else
    std::copy(features, features + feature_dimension_, scaled);
}

void AnbcClassifier::fit() {
  const int classes = classCount();
  const int dim = feature_dimension_;
  std::vector<double> x(dim);
  // The rows each class is fitted on: its training rows and its buffered rows.
  auto forEachRow = [&](auto&& visit) {
    for (std::size_t i = 0; i < train_labels_.size(); ++i) {
      prepare(train_rows_.data() + i * dim, x.data());
      visit(train_labels_[i], x.data());
    }
    for (std::size_t i = 0; i < buffer_count_; ++i) {
      prepare(buffer_rows_.data() + i * dim, x.data());
      visit(buffer_labels_[i], x.data());
    }
  };

  std::vector<double> count(classes, 0.0);
  mu_.assign(classes, std::vector<double>(dim, 0.0));
  sigma_.assign(classes, std::vector<double>(dim, 0.0));
  std::vector<double> all_mean(dim, 0.0), all_m2(dim, 0.0);
  double all_n = 0.0;
  forEachRow([&](int c, const double* v) {
    count[c] += 1.0;
    all_n += 1.0;
    for (int j = 0; j < dim; ++j) {
      mu_[c][j] += v[j];
      all_mean[j] += v[j];
    }
  });
  for (int c = 0; c < classes; ++c)
    for (int j = 0; j < dim; ++j) mu_[c][j] /= count[c];
  for (int j = 0; j < dim; ++j) all_mean[j] /= all_n;
  forEachRow([&](int c, const double* v) {
    for (int j = 0; j < dim; ++j) {
      sigma_[c][j] += (v[j] - mu_[c][j]) * (v[j] - mu_[c][j]);
      all_m2[j] += (v[j] - all_mean[j]) * (v[j] - all_mean[j]);
    }
  });
  log_norm_.assign(static_cast<std::size_t>(classes) * dim, 0.0);
  inv_two_var_.assign(static_cast<std::size_t>(classes) * dim, 0.0);
  for (int c = 0; c < classes; ++c)
    for (int j = 0; j < dim; ++j) {
      double s = std::sqrt(sigma_[c][j] / (count[c] - 1.0));
      if (!(s > 0.0)) {
        const double overall = all_n > 1 ? std::sqrt(all_m2[j] / (all_n - 1.0)) : 0.0;
        s = overall > 0.0 ? kSigmaFloorFraction * overall : kSigmaFloorAbsolute;
      }
      sigma_[c][j] = s;
    }
  for (int c = 0; c < classes; ++c)
    for (int j = 0; j < dim; ++j) {
      log_norm_[c * dim + j] = std::log(sigma_[c][j]) + kLogSqrtTwoPi;
      inv_two_var_[c * dim + j] = 1.0 / (2.0 * sigma_[c][j] * sigma_[c][j]);
    }
  ll_mean_.assign(classes, 0.0);
  ll_std_.assign(classes, 0.0);
  threshold_.assign(classes, 0.0);
  for (int c = 0; c < classes; ++c) fitThreshold(c);
}

void AnbcClassifier::fitThreshold(int c) {
  const int dim = feature_dimension_;
  std::vector<double> x(dim), ll;
  for (std::size_t i = 0; i < train_labels_.size(); ++i)
    if (train_labels_[i] == c) {
      prepare(train_rows_.data() + i * dim, x.data());
      ll.push_back(classLogLikelihood(c, x.data()));
    }
  for (std::size_t i = 0; i < buffer_count_; ++i)
    if (buffer_labels_[i] == c) {
      prepare(buffer_rows_.data() + i * dim, x.data());
      ll.push_back(classLogLikelihood(c, x.data()));
    }
  double mean = 0.0;
  for (double v : ll) mean += v;
  mean /= static_cast<double>(ll.size());
  double var = 0.0;
  for (double v : ll) var += (v - mean) * (v - mean);
  ll_mean_[c] = mean;
  ll_std_[c] = ll.size() > 1 ? std::sqrt(var / (static_cast<double>(ll.size()) - 1.0)) : 0.0;
  threshold_[c] = ll_mean_[c] - options_.gamma * ll_std_[c];
}

double AnbcClassifier::classLogLikelihood(int c, const double* x) const {
  const int dim = feature_dimension_;
  const double* w = weights_[c].data();
  const double* mu = mu_[c].data();
  const double* ln = log_norm_.data() + static_cast<std::size_t>(c) * dim;
  const double* iv = inv_two_var_.data() + static_cast<std::size_t>(c) * dim;
  double sum = 0.0;
  for (int j = 0; j < dim; ++j) {
    if (w[j] == 0.0) continue;
    const double d = x[j] - mu[j];
    sum += w[j] * (-ln[j] - d * d * iv[j]);
  }
  return sum;
}

void AnbcClassifier::logLikelihoods(const double* features, double* out) const {
  double scaled[kMaxFeatureDimension];
  prepare(features, scaled);
  for (int c = 0; c < classCount(); ++c) out[c] = classLogLikelihood(c, scaled);
}

Prediction AnbcClassifier::predict(const double* features) const {
  Prediction p;
  p.class_count = classCount();
  if (!allFinite(features, feature_dimension_)) return p;  // label -1, rejected
  double ll[kMaxPostureClasses];
  logLikelihoods(features, ll);
  int best = 0;
  for (int c = 1; c < p.class_count; ++c)
    if (ll[c] > ll[best]) best = c;  // ties: the lower class index
  double sum = 0.0;
  for (int c = 0; c < p.class_count; ++c) {
    p.probability[c] = std::exp(ll[c] - ll[best]);
    sum += p.probability[c];
  }
  for (int c = 0; c < p.class_count; ++c) p.probability[c] /= sum;
  p.label = best;
  p.confidence = p.probability[best];
  p.rejected = !(p.confidence >= rejection_threshold_) ||
               (options_.null_rejection && !(ll[best] >= threshold_[best]));
  return p;
}

int AnbcClassifier::predictLabel(const double* features) const {
  if (!allFinite(features, feature_dimension_)) return -1;
  double ll[kMaxPostureClasses];
  logLikelihoods(features, ll);
  int best = 0;
  for (int c = 1; c < classCount(); ++c)
    if (ll[c] > ll[best]) best = c;
  return best;
}

void AnbcClassifier::setWeights(int label, const std::vector<double>& weights) {
  if (!trained()) throw std::logic_error("ANBC: setWeights() before train()");
  if (label < 0 || label >= classCount())
    throw std::invalid_argument("ANBC: class index " + std::to_string(label) + " out of range");
  checkWeights(weights, feature_dimension_, "ANBC");
  weights_[label] = weights;
  fitThreshold(label);
}

void AnbcClassifier::setGamma(double gamma) {
  if (!(gamma >= 0.0) || !std::isfinite(gamma))
    throw std::invalid_argument("ANBC: gamma must be finite and >= 0");
  options_.gamma = gamma;
  for (int c = 0; c < classCount(); ++c) threshold_[c] = ll_mean_[c] - gamma * ll_std_[c];
}

void AnbcClassifier::bufferSample(const double* features, int label) {
  if (options_.buffer_size == 0 || !trained()) return;
  if (label < 0 || label >= classCount() || !allFinite(features, feature_dimension_)) return;
  // Rows are kept in a fixed array; the slot order does not matter to the refit.
  std::copy(features, features + feature_dimension_,
            buffer_rows_.begin() + buffer_next_ * feature_dimension_);
  buffer_labels_[buffer_next_] = label;
  buffer_next_ = (buffer_next_ + 1) % static_cast<std::size_t>(options_.buffer_size);
  buffer_count_ = std::min(buffer_count_ + 1, static_cast<std::size_t>(options_.buffer_size));
  ++since_adapt_;
}

std::size_t AnbcClassifier::adapt() {
  if (!trained()) throw std::logic_error("ANBC: adapt() before train()");
  fit();
  since_adapt_ = 0;
  return buffer_count_;
}

Prediction AnbcClassifier::predictAndAdapt(const double* features) {
  const Prediction p = predict(features);
  if (!p.rejected && p.label >= 0) {
    bufferSample(features, p.label);
    if (options_.adapt_every > 0 && since_adapt_ >= static_cast<std::size_t>(options_.adapt_every))
      adapt();
  }
  return p;
}

void AnbcClassifier::save(const std::string& path) const {
  if (!trained()) throw std::logic_error("ANBC: save() before train()");
  ModelFileWriter w(
      {"sign_hand static posture model: adaptive naive Bayes (thesis 4.4.1, GRT ANBC)",
       "[class_<i>]: per-dimension Gaussian mean and sigma (of scaled features if scaling),",
       "weights, and the mean/stddev of the class' training log-likelihoods; threshold =",
       "ll_mean - gamma * ll_std. [rows]: the training rows the adaptive refit starts from;",
       "the adaptive buffer itself is not saved"});
  writeModelHeader(w, {kType, feature_name_, feature_dimension_, feature_units_, class_names_});
  w.beginSection("anbc");
  w.addInteger("null_rejection", options_.null_rejection ? 1 : 0);
  w.addNumber("gamma", options_.gamma);
  w.addInteger("scaling", options_.scaling ? 1 : 0);
  w.addInteger("buffer_size", options_.buffer_size);
  w.addInteger("adapt_every", options_.adapt_every);
  if (options_.scaling) writeScalingSection(w, scaling_);
  writeRejectionSection(w, rejection_threshold_);
  writeRejectionCalibration(w, rejection_calibration_);
  for (int c = 0; c < classCount(); ++c) {
    w.beginSection(classSection(c));
    w.addNumbers("mean", mu_[c]);
    w.addNumbers("sigma", sigma_[c]);
    w.addNumbers("weights", weights_[c]);
    w.addNumber("ll_mean", ll_mean_[c]);
    w.addNumber("ll_std", ll_std_[c]);
  }
  writeTrainingRows(w, train_rows_, train_labels_, feature_dimension_);
  w.write(path);
}

std::unique_ptr<AnbcClassifier> AnbcClassifier::load(const std::string& path,
                                                     const ModelExpectation& expect) {
  return load(ModelFileReader::read(path, {"rows"}), expect);
}

std::unique_ptr<AnbcClassifier> AnbcClassifier::load(const ModelFileReader& file,
                                                     const ModelExpectation& expect) {
  ModelHeaderLimits limits;
  limits.max_dimension = kMaxFeatureDimension;
  limits.max_classes = kMaxPostureClasses;
  const ModelHeader header = readModelHeader(file, kType, limits, expect);
  const int dim = header.feature_dimension;
  const int classes = static_cast<int>(header.class_names.size());

  const ModelSection& anbc = file.section("anbc");
  AnbcOptions options;
  options.null_rejection = anbc.integer("null_rejection", 0, 1) != 0;
  options.gamma = anbc.number("gamma");
  if (options.gamma < 0.0) anbc.fail(anbc.entry("gamma").line, "gamma must be >= 0");
  options.scaling = anbc.integer("scaling", 0, 1) != 0;
  options.buffer_size = static_cast<int>(anbc.integer("buffer_size", 0, 1 << 24));
  options.adapt_every = static_cast<int>(anbc.integer("adapt_every", 0, 1 << 24));
  options.rejection_threshold = readRejectionThreshold(file);

  auto out = std::make_unique<AnbcClassifier>(options);
  out->class_names_ = header.class_names;
  out->rejection_calibration_ = readRejectionCalibration(file);
  out->feature_name_ = header.feature_name;
  out->feature_dimension_ = dim;
  out->feature_units_ = header.feature_units.empty() ? "unknown" : header.feature_units;
  if (options.scaling) out->scaling_ = readScalingSection(file, dim);
  out->mu_.resize(classes);
  out->sigma_.resize(classes);
  out->weights_.resize(classes);
  out->ll_mean_.resize(classes);
  out->ll_std_.resize(classes);
  out->threshold_.resize(classes);
  out->log_norm_.resize(static_cast<std::size_t>(classes) * dim);
  out->inv_two_var_.resize(static_cast<std::size_t>(classes) * dim);
  for (int c = 0; c < classes; ++c) {
    const ModelSection& s = file.section(classSection(c));
    out->mu_[c] = s.numbers("mean", dim);
    out->sigma_[c] = s.numbers("sigma", dim);
    for (double v : out->sigma_[c])
      if (!(v > 0.0)) s.fail(s.entry("sigma").line, "sigma values must be positive");
    out->weights_[c] = s.numbers("weights", dim);
    try {
      checkWeights(out->weights_[c], dim, "weights");
    } catch (const std::invalid_argument& e) {
      s.fail(s.entry("weights").line, e.what());
    }
    out->ll_mean_[c] = s.number("ll_mean");
    out->ll_std_[c] = s.number("ll_std");
    if (out->ll_std_[c] < 0.0) s.fail(s.entry("ll_std").line, "ll_std must be >= 0");
    out->threshold_[c] = out->ll_mean_[c] - options.gamma * out->ll_std_[c];
    for (int j = 0; j < dim; ++j) {
      out->log_norm_[c * dim + j] = std::log(out->sigma_[c][j]) + kLogSqrtTwoPi;
      out->inv_two_var_[c * dim + j] = 1.0 / (2.0 * out->sigma_[c][j] * out->sigma_[c][j]);
    }
  }
  readTrainingRows(file, dim, header.class_names, 2, 2, &out->train_rows_, &out->train_labels_);
  out->buffer_rows_.assign(static_cast<std::size_t>(options.buffer_size) * dim, 0.0);
  out->buffer_labels_.assign(options.buffer_size, -1);
  return out;
}

}  // namespace sign_hand::core
