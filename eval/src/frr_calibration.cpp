#include "sign_hand/eval/frr_calibration.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>
#include <limits>
#include <map>
#include <stdexcept>

#include "sign_hand/classifiers/classifier_registry.h"
#include "sign_hand/eval/cross_validation.h"
#include "sign_hand/eval/eval_model.h"
#include "sign_hand/eval/text_cells.h"

namespace sign_hand::eval {
namespace {

bool acceptedAt(double accept_at, double value, bool higher_rejects_more) {
  if (!std::isfinite(accept_at)) return false;
  return higher_rejects_more ? value <= accept_at : value >= accept_at;
}

}  // namespace

core::RejectionCalibration FrrCalibration::record() const {
  core::RejectionCalibration r;
  r.method = "calibrated";
  r.target_frr = target_frr;
  r.heldout_frr = heldout_frr;
  r.validation = validation;
  return r;
}

std::string FrrCalibration::summary() const {
  return "rejection calibrated: " + key + " = " + fmt("%.4g", value) + " (target FRR " +
         fmt("%.1f", 100.0 * target_frr) + " %, held-out FRR " + fmt("%.2f", 100.0 * heldout_frr) +
         " %, held-out accuracy " + fmt("%.2f", 100.0 * heldout_accuracy) + " % of " +
         std::to_string(samples) + " samples, " + validation + ")";
}

double chooseTargetFrrValue(std::vector<double> accept_at, bool higher_rejects_more,
                            double target_frr, double max_value) {
  if (accept_at.empty()) throw std::invalid_argument("rejection calibration: no predictions");
  const std::size_t n = accept_at.size();
  std::vector<double> finite;
  for (double a : accept_at)
    if (std::isfinite(a)) finite.push_back(a);
  const long never = static_cast<long>(n - finite.size());
  const long allowed = static_cast<long>(std::floor(target_frr * static_cast<double>(n) + 1e-9));
  const long k = allowed - never;  // samples the threshold itself may still reject
  if (higher_rejects_more) {
    std::sort(finite.begin(), finite.end());
    double v;
    if (k < 0 || finite.empty())
      v = 0.0;  // the budget is spent: reject nothing more
    else if (k >= static_cast<long>(finite.size()))
      v = max_value;
    else
      v = finite[k];  // fewer than k+1 values lie below it
    return std::clamp(v, 0.0, max_value);
  }
  std::sort(finite.begin(), finite.end(), std::greater<double>());
  double v;
  if (finite.empty() || k >= static_cast<long>(finite.size()))
    v = 0.0;
  else if (k < 0)
    v = finite.front();  // accept every sample a value can accept
  else
    v = finite[k];  // fewer than k+1 values lie above it
  return std::max(0.0, v);
}

FrrCalibration calibrateToTargetFrr(const std::string& classifier,
                                    const core::ClassifierParams& params, const EvalData& train,
                                    double target_frr, int folds, unsigned seed) {
  if (train.size() == 0) throw std::invalid_argument("rejection calibration: no training data");
  const core::RejectionPolicy policy = core::rejectionPolicy(classifier, params);
  const bool higher_rejects_more = policy.key != "gamma";
  FrrCalibration out;
  out.key = policy.key;
  out.target_frr = target_frr;

  std::vector<Fold> split;
  const std::vector<std::string> subjects = distinctSubjects(train.subjects);
  if (subjects.size() >= 2) {
    const int f = static_cast<int>(std::min<std::size_t>(std::max(folds, 2), subjects.size()));
    split = leaveSubjectsOutFolds(train.subjects, f);
    out.validation = "leave-subjects-out " + std::to_string(split.size()) + " folds of " +
                     std::to_string(subjects.size()) + " subjects";
  } else {
    const int f = static_cast<int>(std::min<std::size_t>(std::max(folds, 2), train.size()));
    split = stratifiedKFolds(train.labels(), f, seed);
    out.validation = "stratified " + std::to_string(split.size()) + "-fold (one subject)";
  }

  // The fold models: the same classifier and parameters, the knob at its accepting end.
  core::ClassifierParams inner = params;
  inner.set("rejection", core::kRejectionThesis);
  if (higher_rejects_more) inner.set(policy.key, "0");

  std::vector<double> accept_at;
  std::vector<bool> correct;
  std::vector<std::string> held_subject;  // per pooled prediction: whose, which class
  std::size_t used = 0;
  std::string last_error;
  for (const Fold& fold : split) {
    const EvalData fit = train.subset(fold.train), held = train.subset(fold.test);
    std::unique_ptr<EvalModel> m = makeEvalModel(classifier, inner);
    try {
      m->train(fit);
    } catch (const std::invalid_argument& e) {
      last_error = e.what();
      continue;
    }
    ++used;
    for (std::size_t i = 0; i < held.size(); ++i) {
      const EvalOutcome o = m->predict(held, i);
      accept_at.push_back(o.label >= 0 ? o.accept_at : std::numeric_limits<double>::quiet_NaN());
      correct.push_back(o.label >= 0 && o.label == held.labels()[i]);
      held_subject.push_back((held.subjects.empty() ? std::string() : held.subjects[i]) + '\t' +
                             std::to_string(held.labels()[i]));
    }
  }
  if (used == 0 || accept_at.empty())
    throw std::invalid_argument(classifier + " rejection calibration: no fold could be trained (" +
                                last_error + ")");
  if (used < split.size()) out.validation += ", " + std::to_string(used) + " used";
  out.value = chooseTargetFrrValue(accept_at, higher_rejects_more, target_frr);
  if (subjects.size() >= 2) {
    // The target holds for every held-out person's every posture, not only for their pool:
    // the most lenient of the (subject, class) groups' own values. Live, a hold is rejected
    // when most of its frames are, so what a new signer meets is the FRR of their own version
    // of each posture. The pool's value is set by the subjects most like each other: on the
    // simulated signers (more alike than real ones, docs/simulator.md) it reached p >= 0.98
    // for angle features, and the demo's signer's L, held out, scored 0.81 (h10f2, session 6).
    std::map<std::string, std::vector<double>> per_subject;
    for (std::size_t i = 0; i < accept_at.size(); ++i)
      per_subject[held_subject[i]].push_back(accept_at[i]);
    for (const auto& [subject, values] : per_subject) {
      (void)subject;
      const double v = chooseTargetFrrValue(values, higher_rejects_more, target_frr);
      out.value = higher_rejects_more ? std::min(out.value, v) : std::max(out.value, v);
    }
    out.validation += ", target met by every held-out subject and class";
  }
  out.samples = accept_at.size();
  std::size_t rejected = 0, right = 0;
  for (std::size_t i = 0; i < accept_at.size(); ++i) {
    if (!acceptedAt(accept_at[i], out.value, higher_rejects_more))
      ++rejected;
    else if (correct[i])
      ++right;
  }
  out.heldout_frr = static_cast<double>(rejected) / static_cast<double>(out.samples);
  out.heldout_accuracy = static_cast<double>(right) / static_cast<double>(out.samples);
  return out;
}

}  // namespace sign_hand::eval
