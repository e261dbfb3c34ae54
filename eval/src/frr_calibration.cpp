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

double chooseEveryGroupValue(const std::vector<std::vector<double>>& groups,
                             bool higher_rejects_more, double target_frr, double group_frr,
                             double max_value) {
  std::vector<double> pool;
  for (const std::vector<double>& g : groups) pool.insert(pool.end(), g.begin(), g.end());
  double v = chooseTargetFrrValue(pool, higher_rejects_more, target_frr, max_value);
  for (const std::vector<double>& g : groups) {
    if (g.empty()) continue;
    const double own = chooseTargetFrrValue(g, higher_rejects_more, group_frr, max_value);
    v = higher_rejects_more ? std::min(v, own) : std::max(v, own);
  }
  return v;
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
                                    double target_frr, int folds, unsigned seed, double group_frr) {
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
  std::vector<std::string> held_group;  // per pooled prediction: whose, which class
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
      held_group.push_back((held.subjects.empty() ? std::string() : held.subjects[i]) + '\t' +
                           std::to_string(held.labels()[i]));
    }
  }
  if (used == 0 || accept_at.empty())
    throw std::invalid_argument(classifier + " rejection calibration: no fold could be trained (" +
                                last_error + ")");
  if (used < split.size()) out.validation += ", " + std::to_string(used) + " used";
  // The groups: one per held-out subject and class where subjects were held out, else one.
  // Live, a hold is rejected when most of its frames are, so what a new signer meets is the
  // rejection of their own version of each posture, not the pool's: the pool's value is set by
  // the signers most like each other (on the plain simulated signers p >= 0.98, and the demo
  // signer's L, held out, scored 0.81; h10f2, session 6). Meeting the pool's target in every
  // group, though, makes the worst group of a hundred or more set the threshold from its two
  // or three least certain samples (0.14 for the 19 HRI classes): the bound per group is
  // group_frr, a fraction a hold still survives (the debouncer needs 3/4 of its window).
  std::vector<std::vector<double>> groups;
  if (subjects.size() >= 2) {
    std::map<std::string, std::size_t> slot;  // "subject\tclass" -> index in groups
    for (std::size_t i = 0; i < accept_at.size(); ++i) {
      const auto [it, fresh] = slot.emplace(held_group[i], groups.size());
      if (fresh) groups.emplace_back();
      groups[it->second].push_back(accept_at[i]);
    }
    out.validation += ", at most " + fmt("%g", 100.0 * std::max(group_frr, target_frr)) +
                      " % of any held-out subject's class";
  } else {
    groups.push_back(accept_at);
  }
  // One subject: the pool alone (a bound of 1 is met by any value).
  const double bound = subjects.size() >= 2 ? std::max(group_frr, target_frr) : 1.0;
  out.value = chooseEveryGroupValue(groups, higher_rejects_more, target_frr, bound);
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
