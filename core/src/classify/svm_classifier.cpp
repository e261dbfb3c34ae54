#include "sign_hand/classify/svm_classifier.h"

#include "sign_hand/classify/model_header.h"

#include <svm.h>

#include <cmath>
#include <cstdlib>
#include <iterator>
#include <sstream>
#include <stdexcept>

#include "sign_hand/classify/model_file.h"
#include "sign_hand/data/posture_dataset.h"

namespace sign_hand::core {
namespace {

constexpr int kMaxFeatureDimension = 1024;

void checkTrainingData(const PostureDataset& data) {
  if (data.size() == 0) throw std::invalid_argument("SVM training: the dataset is empty");
  if (data.dimension <= 0 || data.dimension > kMaxFeatureDimension)
    throw std::invalid_argument("SVM training: feature dimension " +
                                std::to_string(data.dimension) + " unsupported");
  if (data.features.size() != data.size() * static_cast<std::size_t>(data.dimension))
    throw std::invalid_argument(
        "SVM training: feature matrix size does not match rows x dimension");
  const int classes = static_cast<int>(data.class_names.size());
  if (classes < 2 || classes > kMaxPostureClasses)
    throw std::invalid_argument("SVM training: " + std::to_string(classes) + " classes; 2.." +
                                std::to_string(kMaxPostureClasses) + " supported");
  for (int l : data.labels)
    if (l < 0 || l >= classes)
      throw std::invalid_argument("SVM training: label index " + std::to_string(l) +
                                  " out of range");
  for (double v : data.features)
    if (!std::isfinite(v)) throw std::invalid_argument("SVM training: non-finite feature value");
  const std::vector<std::size_t> counts = data.classCounts();
  std::string empty;
  for (int c = 0; c < classes; ++c)
    if (counts[c] == 0) empty += (empty.empty() ? "" : ", ") + data.class_names[c];
  if (!empty.empty())
    throw std::invalid_argument("SVM training: no samples for class(es) " + empty);
}

// An infinite feature would give a confident answer from the sigmoid's saturation, a NaN a
// meaningless one: neither is a recognition.
bool allFinite(const double* x, int n) {
  for (int i = 0; i < n; ++i)
    if (!std::isfinite(x[i])) return false;
  return true;
}

}  // namespace

SvmPostureClassifier::SvmPostureClassifier(SvmTrainingOptions options) : options_(options) {
  if (!(options_.C > 0.0)) throw std::invalid_argument("SVM: C must be positive");
  if (!(options_.tolerance > 0.0)) throw std::invalid_argument("SVM: tolerance must be positive");
  if (!(options_.cache_mb > 0.0)) throw std::invalid_argument("SVM: cache size must be positive");
  setRejectionThreshold(options_.rejection_threshold);
  // libsvm prints training progress, and warnings from its probability code, to stdout.
  silenceLibsvm();
}

SvmPostureClassifier::~SvmPostureClassifier() = default;

void SvmPostureClassifier::train(const PostureDataset& data) {
  checkTrainingData(data);
  const int dim = data.dimension;
  const std::size_t n = data.size();
  const FeatureScaling scaling = FeatureScaling::fit(data.features.data(), n, dim);

  // libsvm's problem: scaled dense vectors (all dimensions, zeros kept).
  std::vector<svm_node> x_space(n * static_cast<std::size_t>(dim + 1));
  std::vector<svm_node*> x(n);
  std::vector<double> y(n);
  std::vector<double> scaled(dim);
  for (std::size_t i = 0; i < n; ++i) {
    scaling.apply(data.row(i), scaled.data());
    x[i] = &x_space[i * (dim + 1)];
    toLibsvmNodes(scaled.data(), dim, x[i]);
    y[i] = data.labels[i];
  }
  svm_problem problem{};
  problem.l = static_cast<int>(n);
  problem.y = y.data();
  problem.x = x.data();

  svm_parameter param{};
  param.svm_type = C_SVC;
  param.kernel_type = LINEAR;
  param.degree = 3;  // unused by the linear kernel; libsvm's defaults
  param.gamma = 1.0 / dim;
  param.coef0 = 0;
  param.cache_size = options_.cache_mb;
  param.eps = options_.tolerance;
  param.C = options_.C;
  param.nr_weight = 0;
  param.shrinking = options_.shrinking ? 1 : 0;
  param.probability = 1;
  if (const char* error = svm_check_parameter(&problem, &param))
    throw std::invalid_argument(std::string("SVM training: libsvm refuses the parameters: ") +
                                error);

  std::srand(options_.seed);
  svm_model* trained = svm_train(&problem, &param);
  if (!trained) throw std::runtime_error("SVM training: svm_train failed");
  std::string text;
  try {
    text = libsvmModelText(*trained);
  } catch (...) {
    svm_free_and_destroy_model(&trained);
    throw;
  }
  // The trained model points into x_space (free_sv = 0): free it while x_space lives.
  svm_free_and_destroy_model(&trained);

  scaling_ = scaling;
  class_names_ = data.class_names;
  feature_name_ = data.feature_name;
  feature_dimension_ = dim;
  feature_units_ = data.feature_units.empty() ? "unknown" : data.feature_units;
  training_samples_ = n;
  adoptLibsvmText(std::move(text), "<trained model>");
}

void SvmPostureClassifier::adoptLibsvmText(std::string text, const std::string& where) {
  std::vector<std::string> lines;
  std::size_t start = 0;
  while (start < text.size()) {
    std::size_t end = text.find('\n', start);
    if (end == std::string::npos) end = text.size();
    lines.push_back(text.substr(start, end - start));
    start = end + 1;
  }
  LibsvmModelPtr model = parseLibsvmModel(lines, 1, where, feature_dimension_, classCount());
  fast_ = LinearOvoSvm(*model, scaling_);
  model_ = std::move(model);
  libsvm_text_ = std::move(text);
}

Prediction SvmPostureClassifier::finish(int label, const double* probability) const {
  Prediction p;
  p.class_count = classCount();
  for (int c = 0; c < p.class_count; ++c) p.probability[c] = probability[c];
  p.label = label;
  p.confidence = probability[label];
  p.rejected = !(p.confidence >= rejection_threshold_);
  return p;
}

Prediction SvmPostureClassifier::predict(const double* features) const {
  if (!allFinite(features, feature_dimension_)) {
    Prediction none;  // label -1, rejected
    none.class_count = classCount();
    return none;
  }
  double probability[kMaxPostureClasses];
  const int label = fast_.predictProbability(features, probability);
  return finish(label, probability);
}

int SvmPostureClassifier::predictLabel(const double* features) const {
  return allFinite(features, feature_dimension_) ? fast_.predictLabel(features) : -1;
}

Prediction SvmPostureClassifier::predictWithLibsvm(const double* features) const {
  std::vector<double> scaled(feature_dimension_);
  scaling_.apply(features, scaled.data());
  std::vector<svm_node> nodes(feature_dimension_ + 1);
  toLibsvmNodes(scaled.data(), feature_dimension_, nodes.data());
  std::vector<double> estimates(classCount());
  const int label =
      static_cast<int>(svm_predict_probability(model_.get(), nodes.data(), estimates.data()));
  // libsvm lists probabilities in its own class order, model->label[i] naming each.
  double probability[kMaxPostureClasses];
  for (int i = 0; i < classCount(); ++i) probability[model_->label[i]] = estimates[i];
  return finish(label, probability);
}

int SvmPostureClassifier::predictLabelWithLibsvm(const double* features) const {
  std::vector<double> scaled(feature_dimension_);
  scaling_.apply(features, scaled.data());
  std::vector<svm_node> nodes(feature_dimension_ + 1);
  toLibsvmNodes(scaled.data(), feature_dimension_, nodes.data());
  return static_cast<int>(svm_predict(model_.get(), nodes.data()));
}

void SvmPostureClassifier::save(const std::string& path) const {
  if (!trained()) throw std::logic_error("SVM: save() before train()");
  ModelFileWriter w(
      {"sign_hand static posture model: multi-class SVM (thesis 4.4.3)",
       "features are scaled to [lower, upper] with the training min/max, then fed to [libsvm]"});
  writeModelHeader(w, {kType, feature_name_, feature_dimension_, feature_units_, class_names_});
  writeScalingSection(w, scaling_);
  writeRejectionSection(w, rejection_threshold_);
  writeRejectionCalibration(w, rejection_calibration_);
  w.beginSection("training");
  w.add("svm_type", "c_svc");
  w.add("kernel", "linear");
  w.addNumber("C", options_.C);
  w.addNumber("tolerance", options_.tolerance);
  w.addNumber("cache_mb", options_.cache_mb);
  w.addInteger("shrinking", options_.shrinking ? 1 : 0);
  w.addInteger("probability", 1);
  w.addInteger("seed", options_.seed);
  w.addInteger("samples", static_cast<long long>(training_samples_));
  w.addInteger("libsvm_version", LIBSVM_VERSION);
  if (!provenance_.empty()) {
    w.beginSection("provenance");
    for (const auto& [key, value] : provenance_) {
      std::istringstream words(value);
      std::vector<std::string> v{std::istream_iterator<std::string>(words),
                                 std::istream_iterator<std::string>()};
      if (!v.empty()) w.add(key, v);
    }
  }
  w.addRawSection("libsvm", libsvm_text_);
  w.write(path);
}

std::unique_ptr<SvmPostureClassifier> SvmPostureClassifier::load(const std::string& path,
                                                                 const ModelExpectation& expect) {
  return load(ModelFileReader::read(path, {"libsvm"}), expect);
}

std::unique_ptr<SvmPostureClassifier> SvmPostureClassifier::load(const ModelFileReader& file,
                                                                 const ModelExpectation& expect) {
  const std::string& path = file.path();

  ModelHeaderLimits limits;
  limits.max_dimension = kMaxFeatureDimension;
  limits.max_classes = kMaxPostureClasses;
  limits.units_required = true;
  const ModelHeader header = readModelHeader(file, kType, limits, expect);
  const std::string& feature_name = header.feature_name;
  const int dim = header.feature_dimension;
  const std::string& units = header.feature_units;
  const std::vector<std::string>& names = header.class_names;
  const int count = static_cast<int>(names.size());

  FeatureScaling scaling = readScalingSection(file, dim);
  const double threshold = readRejectionThreshold(file);

  const ModelSection& training = file.section("training");
  SvmTrainingOptions options;
  options.C = training.number("C");
  options.tolerance = training.number("tolerance");
  options.cache_mb = training.number("cache_mb");
  options.shrinking = training.integer("shrinking", 0, 1) != 0;
  options.seed = static_cast<unsigned>(training.integer("seed", 0, 0xffffffffLL));
  options.rejection_threshold = threshold;
  if (!(options.C > 0.0) || !(options.tolerance > 0.0) || !(options.cache_mb > 0.0))
    training.fail(training.line(), "C, tolerance and cache_mb must be positive");
  const long long samples = training.integer("samples", 1, 1LL << 40);

  auto out = std::make_unique<SvmPostureClassifier>(options);
  out->class_names_ = names;
  out->feature_name_ = feature_name;
  out->feature_dimension_ = dim;
  out->feature_units_ = units;
  out->rejection_threshold_ = threshold;
  out->rejection_calibration_ = readRejectionCalibration(file);
  out->training_samples_ = static_cast<std::size_t>(samples);
  out->scaling_ = std::move(scaling);
  if (file.has("provenance")) {
    // Informational only (what it was trained from), in the file's order.
    const ModelSection& provenance = file.section("provenance");
    for (const std::string& key : provenance.keys()) {
      std::string value;
      for (const std::string& v : provenance.entry(key).values)
        value += (value.empty() ? "" : " ") + v;
      if (!value.empty()) out->provenance_.emplace_back(key, value);
    }
  }

  const ModelSection& libsvm = file.section("libsvm");
  std::string text;
  for (const std::string& l : libsvm.rawLines()) text += l + "\n";
  LibsvmModelPtr parsed =
      parseLibsvmModel(libsvm.rawLines(), libsvm.rawFirstLine(), path, dim, count);
  try {
    out->fast_ = LinearOvoSvm(*parsed, out->scaling_);
  } catch (const std::invalid_argument& e) {
    libsvm.fail(libsvm.rawFirstLine(), e.what());
  }
  out->model_ = std::move(parsed);
  out->libsvm_text_ = std::move(text);
  return out;
}

}  // namespace sign_hand::core
