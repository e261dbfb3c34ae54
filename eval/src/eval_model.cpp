#include "sign_hand/eval/eval_model.h"

#include <svm.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <set>
#include <stdexcept>

#include "sign_hand/classify/anbc_classifier.h"
#include "sign_hand/classify/feature_scaling.h"
#include "sign_hand/classify/knn_classifier.h"
#include "sign_hand/classify/libsvm_model.h"
#include "sign_hand/dynamic/dhmm_classifier.h"
#include "sign_hand/dynamic/dtw_classifier.h"
#include "sign_hand/dynamic/dtw_model_selection.h"
#include "sign_hand/eval/frr_calibration.h"
#include "sign_hand/eval/text_cells.h"

namespace sign_hand::eval {
namespace {

void requireKind(const EvalData& data, bool dynamic, const std::string& who) {
  if (data.dynamic != dynamic)
    throw std::invalid_argument(who + (dynamic ? " classifies gesture time series, not posture "
                                                 "feature vectors"
                                               : " classifies posture feature vectors, not "
                                                 "gesture time series"));
}

// ---- static classifiers through the factory (svm linear, knn, anbc)
class PostureModel : public EvalModel {
 public:
  PostureModel(const std::string& name, const core::ClassifierParams& params) {
    classifier_ = name;
    params_ = params;
    factory_params_ = params;
    factory_params_.values.erase("kernel");              // "linear" is the factory's only kernel
    core::makePostureClassifier(name, factory_params_);  // validates the keys now
  }
  void train(const EvalData& data) override {
    requireKind(data, false, classifier_);
    notes_.clear();
    // A class with too few rows is skipped (named in notes()), not the whole run; the
    // model's labels are mapped back to the data's classes.
    const core::PostureDataset fit = core::skipSparseClasses(
        data.postures, core::minRowsPerClass(classifier_), classifier_, &notes_);
    core::ClassifierParams p = trainingParams(data);
    p.values.erase("kernel");
    model_ = core::makePostureClassifier(classifier_, p);
    model_->train(fit);
    names_ = data.postures.class_names;
    to_data_.clear();
    for (const std::string& n : model_->classNames())
      to_data_.push_back(
          static_cast<int>(std::find(names_.begin(), names_.end(), n) - names_.begin()));
  }
  EvalOutcome predict(const EvalData& data, std::size_t i) override {
    const core::Prediction p = model_->predict(data.postures.row(i));
    const int label = p.label >= 0 ? to_data_[p.label] : -1;
    // Rejected although confident enough: another test (null rejection) refused it.
    const bool other = p.rejected && p.confidence >= model_->rejectionThreshold();
    return {label, p.confidence, p.rejected,
            label >= 0 && !other ? p.confidence : std::numeric_limits<double>::quiet_NaN()};
  }
  std::vector<std::string> classNames() const override { return names_; }
  RejectionKnob rejectionKnob() const override {
    if (classifier_ == "svm")
      return {"reject",
              "SVM probability threshold",
              true,
              {0.0, 0.3, 0.5, 0.6, 0.7, 0.8, 0.9, 0.95, 0.99}};
    if (classifier_ == "knn")
      return {"null_coeff",
              "k-NN null-rejection coefficient (mu + g sigma)",
              false,
              {0.0, 1.0, 2.0, 3.0, 5.0, 10.0, 20.0, 30.0, 50.0, 100.0}};
    return {"gamma",
            "ANBC null-rejection coefficient (mu - g sigma)",
            false,
            {0.0, 1.0, 2.0, 3.0, 5.0, 10.0, 20.0, 50.0}};
  }
  void setRejection(double value) override {
    const RejectionKnob knob = rejectionKnob();
    params_.set(knob.key, value);
    factory_params_.set(knob.key, value);
    if (classifier_ == "svm") {
      model_->setRejectionThreshold(value);
    } else if (classifier_ == "anbc") {
      static_cast<core::AnbcClassifier&>(*model_).setGamma(value);
    } else {
      static_cast<core::KnnClassifier&>(*model_).setNullRejection(true, value);
    }
  }
  std::string describe() const override {
    return classifier_ + " (" + (params_.values.empty() ? "defaults" : params_.str()) + ")";
  }

 private:
  core::ClassifierParams factory_params_;
  std::unique_ptr<core::PostureClassifier> model_;
  std::vector<std::string> names_;  // the training data's classes
  std::vector<int> to_data_;        // model class -> index into names_
};

// ---- libsvm with an RBF kernel: the search's alternative to the thesis' linear kernel.
class RbfSvmModel : public EvalModel {
 public:
  explicit RbfSvmModel(const core::ClassifierParams& params) {
    classifier_ = "svm";
    params_ = params;
    const core::ClassifierSpec& row = core::findClassifier("svm");
    row.checkKeys(params);
    C_ = row.number(params, "C");
    gamma_ = row.number(params, "gamma");
    reject_ = row.number(params, "reject");
    seed_ = static_cast<unsigned>(row.integer(params, "seed"));
    core::silenceLibsvm();
  }
  ~RbfSvmModel() override { release(); }
  void train(const EvalData& data) override {
    requireKind(data, false, "svm");
    reject_ = core::findClassifier("svm").number(trainingParams(data), "reject");
    const core::PostureDataset& d = data.postures;
    if (d.size() == 0) throw std::invalid_argument("svm: empty training set");
    release();
    dim_ = d.dimension;
    names_ = d.class_names;
    scaling_ = core::FeatureScaling::fit(d.features.data(), d.size(), dim_);
    x_space_.assign(d.size() * (dim_ + 1), svm_node{});
    x_.resize(d.size());
    y_.resize(d.size());
    std::vector<double> scaled(dim_);
    for (std::size_t i = 0; i < d.size(); ++i) {
      scaling_.apply(d.row(i), scaled.data());
      x_[i] = &x_space_[i * (dim_ + 1)];
      core::toLibsvmNodes(scaled.data(), dim_, x_[i]);
      y_[i] = d.labels[i];
    }
    problem_ = svm_problem{};
    problem_.l = static_cast<int>(d.size());
    problem_.y = y_.data();
    problem_.x = x_.data();
    param_ = svm_parameter{};
    param_.svm_type = C_SVC;
    param_.kernel_type = RBF;
    param_.gamma = gamma_ > 0 ? gamma_ : 1.0 / dim_;
    param_.cache_size = 100;
    param_.eps = 1e-3;
    param_.C = C_;
    param_.shrinking = 1;
    param_.probability = 1;
    if (const char* e = svm_check_parameter(&problem_, &param_))
      throw std::invalid_argument(std::string("svm: libsvm refuses the parameters: ") + e);
    std::srand(seed_);
    model_ = svm_train(&problem_, &param_);  // keeps pointers into x_space_
    if (!model_) throw std::runtime_error("svm: svm_train failed");
    query_.assign(dim_ + 1, svm_node{});
    scaled_.assign(dim_, 0.0);
    probability_.assign(names_.size(), 0.0);
  }
  EvalOutcome predict(const EvalData& data, std::size_t i) override {
    scaling_.apply(data.postures.row(i), scaled_.data());
    core::toLibsvmNodes(scaled_.data(), dim_, query_.data());
    const int label =
        static_cast<int>(svm_predict_probability(model_, query_.data(), probability_.data()));
    // libsvm orders probabilities by its model's label order.
    double confidence = 0.0;
    for (int k = 0; k < model_->nr_class; ++k)
      if (model_->label[k] == label) confidence = probability_[k];
    return {label, confidence, confidence < reject_, confidence};
  }
  std::vector<std::string> classNames() const override { return names_; }
  RejectionKnob rejectionKnob() const override {
    return {"reject",
            "SVM probability threshold",
            true,
            {0.0, 0.3, 0.5, 0.6, 0.7, 0.8, 0.9, 0.95, 0.99}};
  }
  void setRejection(double value) override {
    reject_ = value;
    params_.set("reject", value);
  }
  std::string describe() const override {
    return "svm (kernel=rbf,C=" + fmt("%g", C_) +
           ",gamma=" + fmt("%g", gamma_ > 0 ? gamma_ : (dim_ ? 1.0 / dim_ : 0.0)) +
           ",reject=" + fmt("%g", reject_) + ")";
  }

 private:
  void release() {
    if (model_) svm_free_and_destroy_model(&model_);
    model_ = nullptr;
  }
  double C_, gamma_, reject_;
  unsigned seed_;
  int dim_ = 0;
  std::vector<std::string> names_;
  core::FeatureScaling scaling_;
  std::vector<svm_node> x_space_, query_;
  std::vector<svm_node*> x_;
  std::vector<double> y_, scaled_, probability_;
  svm_problem problem_{};
  svm_parameter param_{};
  svm_model* model_ = nullptr;
};

// ---- dynamic classifiers
// Gesture classifiers as the registry makes them (its keys, defaults and checks).
core::DtwClassifier makeDtw(const core::ClassifierParams& p) {
  return std::get<core::DtwClassifier>(core::findClassifier("dtw").make(p));
}

core::DhmmClassifier makeDhmm(const core::ClassifierParams& p) {
  return std::get<core::DhmmClassifier>(core::findClassifier("hmm").make(p));
}

class DtwModel : public EvalModel {
 public:
  explicit DtwModel(const core::ClassifierParams& params) : model_(makeDtw(params)) {
    classifier_ = "dtw";
    params_ = params;
  }
  void train(const EvalData& data) override {
    requireKind(data, true, "dtw");
    // Subject-wise cross-validation of normalise=auto / resample=-1 / templates=auto /
    // radius=-1 where subjects are known, once, on all of the training data; the rejection is
    // then calibrated for the model chosen (its fold models would otherwise choose again, each
    // on 4/5 of the data: five more selections, 5x the training time on the skeleton set).
    const std::vector<std::string> subjects =
        data.subjects.size() == data.gestures.size() ? data.subjects : std::vector<std::string>{};
    const core::ClassifierParams asked = params_;
    selection_ = {};
    const core::DtwOptions open = makeDtw(params_).options();
    if (open.choose_normalisation || open.choose_resampling || open.choose_templates ||
        open.choose_radius) {
      selection_ = core::selectDtwPreprocessing(data.gestures, subjects, open);
      if (!selection_.empty()) {
        const core::DtwSelectionScore& c = selection_.scores[selection_.chosen];
        params_.set("normalise", std::string(core::seriesNormalisationName(c.normalisation)));
        params_.set("resample", static_cast<double>(c.resample_length));
        params_.set(
            "templates",
            std::string(c.templates == core::DtwTemplateSelection::kAllSamples ? "all" : "medoid"));
        params_.set("radius", c.radius);
      }
    }
    try {
      model_ = makeDtw(trainingParams(data));
    } catch (...) {
      params_ = asked;
      throw;
    }
    params_ = asked;
    model_.train(data.gestures, subjects);
  }
  EvalOutcome predict(const EvalData& data, std::size_t i) override {
    const core::DtwPrediction p = model_.predict(data.gestures.samples[i], &ws_);
    // Accepted while distance <= mu + gamma sigma of the predicted class.
    double accept_at = std::numeric_limits<double>::quiet_NaN();
    if (p.label >= 0 && std::isfinite(p.distance)) {
      const double mu = model_.classMeanDistance(p.label);
      const double sigma = model_.classDistanceDeviation(p.label);
      if (sigma > 0.0)
        accept_at = (p.distance - mu) / sigma;
      else if (p.distance <= mu)
        accept_at = 0.0;
    }
    return {p.label, p.confidence, p.rejected, accept_at};
  }
  std::vector<std::string> classNames() const override { return model_.classNames(); }
  RejectionKnob rejectionKnob() const override {
    return {"gamma",
            "DTW null-rejection coefficient (mu + g sigma)",
            false,
            {0.0, 0.5, 1.0, 1.5, 2.0, 2.5, 3.0, 4.0, 5.0, 10.0}};
  }
  void setRejection(double value) override {
    params_.set("gamma", value);
    model_.setRejectionGamma(value);
  }
  std::string describe() const override {
    const core::DtwOptions& o = model_.options();
    return "dtw (radius=" + fmt("%g", o.radius) +
           ",smoothing=" + std::to_string(o.smoothing_factor) +
           ",normalise=" + core::seriesNormalisationName(o.normalisation) +
           ",resample=" + std::to_string(o.resample_length) +
           ",templates=" + core::dtwTemplateSelectionName(o.templates) +
           ",gamma=" + fmt("%g", o.rejection_gamma) +
           ",null_rejection=" + (o.null_rejection ? "1" : "0") + ")" +
           (selection_.empty() ? std::string()
                               : "; chosen by cross-validation: " + selection_.str());
  }

 private:
  core::DtwClassifier model_;
  core::DtwWorkspace ws_;
  core::DtwSelection selection_;  // what train() chose by cross-validation
};

class DhmmModel : public EvalModel {
 public:
  explicit DhmmModel(const core::ClassifierParams& params) : model_(makeDhmm(params)) {
    classifier_ = "hmm";
    params_ = params;
  }
  void train(const EvalData& data) override {
    requireKind(data, true, "hmm");
    model_ = makeDhmm(trainingParams(data));
    model_.train(data.gestures);
  }
  EvalOutcome predict(const EvalData& data, std::size_t i) override {
    const core::DhmmPrediction p = model_.predict(data.gestures.samples[i], &ws_);
    // Accepted while confidence > threshold: just below the confidence.
    const double accept_at = p.label >= 0 && p.confidence > 0.0
                                 ? std::nextafter(p.confidence, 0.0)
                                 : std::numeric_limits<double>::quiet_NaN();
    return {p.label, p.confidence, p.rejected, accept_at};
  }
  std::vector<std::string> classNames() const override { return model_.classNames(); }
  RejectionKnob rejectionKnob() const override {
    return {
        "threshold", "HMM posterior threshold", true, {0.0, 0.2, 0.4, 0.6, 0.8, 0.9, 0.95, 0.99}};
  }
  void setRejection(double value) override {
    params_.set("threshold", value);
    model_.setRejectionThreshold(value);
  }
  std::string describe() const override {
    const core::DhmmOptions& o = model_.options();
    return "hmm (states=" + std::to_string(o.states) + ",symbols=" + std::to_string(o.symbols) +
           ",delta=" + std::to_string(o.delta) +
           ",downsample=" + std::to_string(o.downsample_factor) +
           ",threshold=" + fmt("%g", o.rejection_threshold) +
           ",null_rejection=" + (o.null_rejection ? "1" : "0") + ")";
  }

 private:
  core::DhmmClassifier model_;
  core::DhmmWorkspace ws_;
};

}  // namespace

bool EvalModel::dynamic() const { return isDynamicClassifier(classifier_); }

core::ClassifierParams EvalModel::trainingParams(const EvalData& data) {
  calibration_.reset();
  const core::RejectionPolicy policy = core::rejectionPolicy(classifier_, params_);
  if (!policy.calibrated) return params_;
  auto c = std::make_shared<FrrCalibration>(
      calibrateToTargetFrr(classifier_, params_, data, policy.target_frr));
  core::ClassifierParams p = params_;
  p.set(policy.key, c->value);
  calibration_ = std::move(c);
  return p;
}

std::vector<std::string> evalClassifierNames() { return core::classifierNames(); }

bool isDynamicClassifier(const std::string& name) {
  for (const core::ClassifierSpec& s : core::classifierRegistry())
    if (s.name == name) return s.dynamic();
  return false;
}

std::unique_ptr<EvalModel> makeEvalModel(const std::string& name,
                                         const core::ClassifierParams& params) {
  const core::ClassifierSpec& spec = core::findClassifier(name);  // throws for an unknown name
  const std::string& classifier = spec.name;
  if (classifier == "svm") {
    const std::string kernel = spec.word(params, "kernel");
    if (kernel == "rbf") return std::make_unique<RbfSvmModel>(params);
    if (params.has("gamma")) throw std::invalid_argument("svm: gamma applies to kernel=rbf only");
    return std::make_unique<PostureModel>(classifier, params);
  }
  if (classifier == "dtw") return std::make_unique<DtwModel>(params);
  if (classifier == "hmm") return std::make_unique<DhmmModel>(params);
  return std::make_unique<PostureModel>(classifier, params);
}

}  // namespace sign_hand::eval
