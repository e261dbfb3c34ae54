#include "sign_hand/eval/enrolment.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <limits>
#include <stdexcept>

#include "sign_hand/classifiers/classifier_registry.h"
#include "sign_hand/classify/anbc_classifier.h"
#include "sign_hand/classify/knn_classifier.h"
#include "sign_hand/classify/svm_classifier.h"
#include "sign_hand/eval/eval_data.h"
#include "sign_hand/eval/eval_model.h"
#include "sign_hand/eval/frr_calibration.h"
#include "sign_hand/eval/text_cells.h"

namespace sign_hand::eval {
namespace {

using core::PostureDataset;

std::string flag(bool b) { return b ? "1" : "0"; }

PostureDataset emptyLike(const PostureDataset& d) {
  PostureDataset out;
  out.feature_name = d.feature_name;
  out.feature_units = d.feature_units;
  out.dimension = d.dimension;
  out.class_names = d.class_names;
  return out;
}

// The replication that makes `signer_rows` rows number signer_share of the base rows.
int replicationFor(const EnrolmentOptions& o, std::size_t base_rows, std::size_t signer_rows) {
  if (signer_rows == 0) return 1;
  const double r = std::round(o.signer_share * static_cast<double>(base_rows) /
                              static_cast<double>(signer_rows));
  return static_cast<int>(std::clamp(r, 1.0, static_cast<double>(std::max(1, o.max_replication))));
}

// base_data plus the signer rows `rows` of `signer`, each `replication` times.
PostureDataset adaptationSet(const PostureDataset& base_data, const PostureDataset& signer,
                             const std::vector<std::size_t>& rows, int replication,
                             const std::string& name) {
  PostureDataset out = base_data;
  out.features.reserve(out.features.size() +
                       rows.size() * static_cast<std::size_t>(replication * out.dimension));
  for (std::size_t i : rows)
    for (int r = 0; r < replication; ++r) out.add(signer.row(i), signer.labels[i], name);
  return out;
}

void checkSameModelData(const core::PostureClassifier& base, const PostureDataset& d,
                        const char* what) {
  if (d.class_names != base.classNames())
    throw std::invalid_argument(std::string("enrolment: the ") + what +
                                " rows' classes differ from the base model's");
  if (d.dimension != base.featureDimension() || d.feature_name != base.featureName())
    throw std::invalid_argument(std::string("enrolment: the ") + what + " rows are " +
                                d.feature_name + " (" + std::to_string(d.dimension) +
                                "-D), the base model expects " + base.featureName() + " (" +
                                std::to_string(base.featureDimension()) + "-D)");
}

double rejectedFraction(const std::vector<double>& accept_at, double threshold) {
  std::size_t rejected = 0;
  for (double a : accept_at)
    if (!(std::isfinite(a) && threshold <= a)) ++rejected;
  return accept_at.empty() ? 0.0
                           : static_cast<double>(rejected) / static_cast<double>(accept_at.size());
}

}  // namespace

std::string postureModelClassifier(const core::PostureClassifier& model) {
  if (dynamic_cast<const core::SvmPostureClassifier*>(&model)) return "svm";
  if (dynamic_cast<const core::KnnClassifier*>(&model)) return "knn";
  if (dynamic_cast<const core::AnbcClassifier*>(&model)) return "anbc";
  throw std::invalid_argument("enrolment: model type '" + model.type() + "' cannot be adapted");
}

core::ClassifierParams postureModelParams(const core::PostureClassifier& model) {
  core::ClassifierParams p;
  if (auto* svm = dynamic_cast<const core::SvmPostureClassifier*>(&model)) {
    p.set("C", svm->options().C);
    p.set("seed", std::to_string(svm->options().seed));
  } else if (auto* knn = dynamic_cast<const core::KnnClassifier*>(&model)) {
    p.set("k", std::to_string(knn->options().k));
    p.set("scaling", flag(knn->options().scaling));
    p.set("null_rejection", flag(knn->options().null_rejection));
    p.set("null_coeff", knn->options().null_coeff);
  } else if (auto* anbc = dynamic_cast<const core::AnbcClassifier*>(&model)) {
    p.set("gamma", anbc->options().gamma);
    p.set("null_rejection", flag(anbc->options().null_rejection));
    p.set("scaling", flag(anbc->options().scaling));
    p.set("buffer", std::to_string(anbc->options().buffer_size));
    p.set("adapt_every", std::to_string(anbc->options().adapt_every));
  } else {
    postureModelClassifier(model);  // throws, naming the type
  }
  p.set("reject", model.rejectionThreshold());
  return p;
}

bool modelTrainingRows(const core::PostureClassifier& model, PostureDataset* out) {
  const std::vector<double>* rows = nullptr;
  const std::vector<int>* labels = nullptr;
  if (auto* knn = dynamic_cast<const core::KnnClassifier*>(&model)) {
    rows = &knn->trainingRows();
    labels = &knn->trainingLabels();
  } else if (auto* anbc = dynamic_cast<const core::AnbcClassifier*>(&model)) {
    rows = &anbc->trainingRows();
    labels = &anbc->trainingLabels();
  } else {
    return false;
  }
  PostureDataset d;
  d.feature_name = model.featureName();
  d.feature_units = model.featureUnits();
  d.dimension = model.featureDimension();
  d.class_names = model.classNames();
  for (std::size_t i = 0; i < labels->size(); ++i)
    d.add(rows->data() + i * static_cast<std::size_t>(d.dimension), (*labels)[i], "base");
  *out = std::move(d);
  return true;
}

EnrolmentResult enrolSigner(const core::PostureClassifier& base, const PostureDataset& base_data,
                            const PostureDataset& signer, const std::string& signer_name,
                            const EnrolmentOptions& options) {
  if (!base.trained()) throw std::invalid_argument("enrolment: the base model is not trained");
  checkSameModelData(base, base_data, "base");
  checkSameModelData(base, signer, "signer's");
  if (signer.size() == 0) throw std::invalid_argument("enrolment: no usable rows of the signer");
  if (base_data.size() == 0) throw std::invalid_argument("enrolment: no base training rows");
  if (!(options.signer_share > 0.0) || !std::isfinite(options.signer_share))
    throw std::invalid_argument("enrolment: signer_share must be a positive number");
  if (options.calibration_folds < 2)
    throw std::invalid_argument("enrolment: calibration_folds must be at least 2");

  EnrolmentResult out;
  out.classifier = postureModelClassifier(base);
  out.params = postureModelParams(base);
  out.base_rows = base_data.size();
  out.signer_rows = signer.size();
  out.base_threshold = base.rejectionThreshold();
  const std::vector<std::size_t> counts = signer.classCounts();
  for (std::size_t c = 0; c < counts.size(); ++c)
    if (counts[c] == 0) out.signer_classes_missing.push_back(signer.class_names[c]);
  out.replication = replicationFor(options, out.base_rows, signer.size());
  out.notes.push_back("weighting: each of the signer's " + std::to_string(signer.size()) +
                      " rows replicated " + std::to_string(out.replication) + " times (" +
                      std::to_string(out.replication * signer.size()) + " copies beside " +
                      std::to_string(out.base_rows) + " base rows, share " +
                      fmt("%.3g", options.signer_share) + ")");
  if (!out.signer_classes_missing.empty()) {
    std::string missing;
    for (const std::string& m : out.signer_classes_missing) missing += " " + m;
    out.notes.push_back("classes the signer did not sign (base data only):" + missing);
  }

  // The rejection threshold for this signer, on their own held-out rows.
  const core::RejectionCalibration& base_cal = base.rejectionCalibration();
  const double target = options.target_frr >= 0.0    ? options.target_frr
                        : base_cal.target_frr >= 0.0 ? base_cal.target_frr
                                                     : core::kDefaultTargetFrr;
  core::RejectionCalibration calibration = base_cal;
  out.threshold = out.base_threshold;
  if (!options.recalibrate) {
    out.notes.push_back("rejection: the base model's threshold kept (recalibration off)");
  } else if (signer.size() < options.min_calibration_rows) {
    out.notes.push_back("rejection: the base model's threshold kept (" +
                        std::to_string(signer.size()) + " signer rows, " +
                        std::to_string(options.min_calibration_rows) + " needed to recalibrate)");
  } else {
    const int k = options.calibration_folds;
    std::vector<int> fold_of(signer.size(), 0);
    {
      std::vector<std::vector<std::size_t>> per_class(signer.class_names.size());
      for (std::size_t i = 0; i < signer.size(); ++i) per_class[signer.labels[i]].push_back(i);
      for (const std::vector<std::size_t>& rows : per_class)
        for (std::size_t j = 0; j < rows.size(); ++j)
          fold_of[rows[j]] = static_cast<int>(j * static_cast<std::size_t>(k) / rows.size());
    }
    core::ClassifierParams inner = out.params;
    inner.set("rejection", core::kRejectionThesis);
    inner.set("reject", "0");
    std::vector<double> accept_at;
    for (int f = 0; f < k; ++f) {
      std::vector<std::size_t> fit_rows, held_rows;
      for (std::size_t i = 0; i < signer.size(); ++i)
        (fold_of[i] == f ? held_rows : fit_rows).push_back(i);
      if (held_rows.empty()) continue;
      const int r = replicationFor(options, out.base_rows, fit_rows.size());
      const EvalData fit =
          EvalData::fromPostures(adaptationSet(base_data, signer, fit_rows, r, signer_name));
      PostureDataset held_set = emptyLike(signer);
      for (std::size_t i : held_rows) held_set.add(signer.row(i), signer.labels[i], signer_name);
      const EvalData held = EvalData::fromPostures(held_set);
      std::unique_ptr<EvalModel> m = makeEvalModel(out.classifier, inner);
      m->train(fit);
      for (std::size_t i = 0; i < held.size(); ++i) {
        const EvalOutcome o = m->predict(held, i);
        accept_at.push_back(o.label >= 0 ? o.accept_at : std::numeric_limits<double>::quiet_NaN());
      }
    }
    // Relaxed, never made stricter: the base threshold meets the target on whole subjects it
    // never saw, while the signer's held-out stretches come from the same recording as the
    // rest and so look more alike than their next recording will (bench_enrol: a stricter
    // threshold from them rejected 5-6 % of the signer's next recording).
    const double signer_value =
        chooseTargetFrrValue(accept_at, /*higher_rejects_more=*/true, target);
    out.threshold = std::min(out.base_threshold, signer_value);
    out.calibration_rows = accept_at.size();
    out.heldout_frr = rejectedFraction(accept_at, out.threshold);
    out.base_threshold_heldout_frr = rejectedFraction(accept_at, out.base_threshold);
    calibration.method = "calibrated";
    calibration.target_frr = target;
    calibration.heldout_frr = out.heldout_frr;
    calibration.validation = "enrolment of " + signer_name + ": " + std::to_string(k) +
                             " contiguous folds of the signer's " + std::to_string(signer.size()) +
                             " rows";
    out.notes.push_back(
        "rejection recalibrated on the signer's held-out rows: reject below " +
        fmt("%.4g", out.threshold) + " (their " + fmt("%.1f", 100.0 * target) + " % quantile " +
        fmt("%.4g", signer_value) + ", never stricter than the base's; target FRR " +
        fmt("%.1f", 100.0 * target) + " %, held-out FRR " + fmt("%.2f", 100.0 * out.heldout_frr) +
        " % of " + std::to_string(out.calibration_rows) + " rows; the base threshold " +
        fmt("%.4g", out.base_threshold) + " would reject " +
        fmt("%.2f", 100.0 * out.base_threshold_heldout_frr) + " %)");
  }

  // The adapted model: every signer row, the threshold just chosen.
  std::vector<std::size_t> all(signer.size());
  for (std::size_t i = 0; i < all.size(); ++i) all[i] = i;
  const PostureDataset adapted =
      adaptationSet(base_data, signer, all, out.replication, signer_name);
  out.params.set("reject", out.threshold);
  out.model = core::makePostureClassifier(out.classifier, out.params);
  out.model->setRejectionCalibration(calibration);
  if (auto* svm = dynamic_cast<core::SvmPostureClassifier*>(out.model.get())) {
    std::vector<std::pair<std::string, std::string>> provenance;
    if (auto* b = dynamic_cast<const core::SvmPostureClassifier*>(&base))
      provenance = b->provenance();
    provenance.emplace_back("enrolled_signer", signer_name);
    provenance.emplace_back("enrolled_rows", std::to_string(signer.size()));
    provenance.emplace_back("enrolled_replication", std::to_string(out.replication));
    provenance.emplace_back("enrolled_base_rows", std::to_string(base_data.size()));
    svm->setProvenance(std::move(provenance));
  }
  out.model->train(adapted);
  if (auto* a = dynamic_cast<core::AnbcClassifier*>(out.model.get())) {
    const auto& b = dynamic_cast<const core::AnbcClassifier&>(base);
    for (int c = 0; c < a->classCount(); ++c) a->setWeights(c, b.weights(c));
  }
  return out;
}

std::string enrolledModelPath(const std::string& base_path, const std::string& name) {
  const bool ok =
      !name.empty() && name != "model" && std::all_of(name.begin(), name.end(), [](char ch) {
        return std::isalnum(static_cast<unsigned char>(ch)) || ch == '_' || ch == '-';
      });
  if (!ok)
    throw std::invalid_argument("enrolment: signer name '" + name +
                                "': letters, digits, '_' and '-' only, not 'model'");
  const std::string ext = ".model";
  const bool has_ext = base_path.size() > ext.size() &&
                       base_path.compare(base_path.size() - ext.size(), ext.size(), ext) == 0;
  const std::string stem = has_ext ? base_path.substr(0, base_path.size() - ext.size()) : base_path;
  return stem + "." + name + ext;
}

}  // namespace sign_hand::eval
