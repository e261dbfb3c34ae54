#include "sign_hand/eval/experiment.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <limits>
#include <stdexcept>

#include "sign_hand/eval/cross_validation.h"
#include "sign_hand/eval/text_cells.h"

namespace sign_hand::eval {
double TestResult::usPerSample() const {
  double us = 0.0;
  std::size_t n = 0;
  for (std::size_t c = 0; c < class_us.size(); ++c) {
    us += class_us[c] * class_timed[c];
    n += class_timed[c];
  }
  return n ? us / n : 0.0;
}

double TestResult::labelAccuracyPercent() const {
  std::size_t right = 0;
  for (std::size_t i = 0; i < outcomes.size(); ++i) right += outcomes[i].label == truth[i];
  return outcomes.empty() ? 0.0 : 100.0 * right / outcomes.size();
}

void TestResult::pool(const TestResult& o) {
  if (o.matrix.classNames() != matrix.classNames())
    throw std::invalid_argument("cannot pool results over different classes");
  const int k = static_cast<int>(matrix.classNames().size());
  for (int t = 0; t < k; ++t) {
    for (int p = 0; p < k; ++p)
      for (std::size_t n = o.matrix.count(t, p); n > 0; --n) matrix.add(t, p, false);
    for (std::size_t n = o.matrix.rowRejected(t); n > 0; --n) matrix.add(t, t, true);
    const std::size_t total = class_timed[t] + o.class_timed[t];
    if (total)
      class_us[t] = (class_us[t] * class_timed[t] + o.class_us[t] * o.class_timed[t]) / total;
    class_timed[t] = total;
  }
  outcomes.insert(outcomes.end(), o.outcomes.begin(), o.outcomes.end());
  truth.insert(truth.end(), o.truth.begin(), o.truth.end());
}

TestResult testModel(EvalModel& model, const EvalData& test, int passes) {
  const std::vector<std::string> names = model.classNames();
  if (test.classNames() != names)
    throw std::invalid_argument("test set classes differ from the model's classes");
  TestResult r;
  r.classifier = model.classifier();
  r.description = model.describe();
  r.matrix = ConfusionMatrix(names);
  r.class_us.assign(names.size(), 0.0);
  r.class_timed.assign(names.size(), 0);
  r.outcomes.resize(test.size());
  r.truth = test.labels();
  std::vector<std::vector<std::size_t>> by_class(names.size());
  for (std::size_t i = 0; i < test.size(); ++i) by_class[test.labels()[i]].push_back(i);
  for (std::size_t c = 0; c < names.size(); ++c) {
    if (by_class[c].empty()) continue;
    double best = std::numeric_limits<double>::infinity();
    for (int pass = 0; pass < std::max(1, passes); ++pass) {
      const auto t0 = std::chrono::steady_clock::now();
      for (std::size_t i : by_class[c]) r.outcomes[i] = model.predict(test, i);
      const auto t1 = std::chrono::steady_clock::now();
      best = std::min(best, std::chrono::duration<double, std::micro>(t1 - t0).count());
    }
    r.class_us[c] = best / by_class[c].size();
    r.class_timed[c] = by_class[c].size();
  }
  for (std::size_t i = 0; i < test.size(); ++i) {
    const EvalOutcome& o = r.outcomes[i];
    // No answer at all (label -1) is a rejection.
    r.matrix.add(test.labels()[i], o.label < 0 ? test.labels()[i] : o.label,
                 o.rejected || o.label < 0);
  }
  return r;
}

const char* protocolName(Protocol p) {
  switch (p) {
    case Protocol::kHoldout:
      return "holdout";
    case Protocol::kLeaveSubjectsOut:
      return "loso";
    case Protocol::kKFold:
      return "kfold";
  }
  return "unknown";
}

Protocol parseProtocol(const std::string& name) {
  for (Protocol p : {Protocol::kHoldout, Protocol::kLeaveSubjectsOut, Protocol::kKFold})
    if (name == protocolName(p)) return p;
  throw std::invalid_argument("unknown protocol '" + name + "' (known: holdout, loso, kfold)");
}

TestResult runProtocol(const ModelMaker& make, const EvalData& train, const EvalData& test,
                       const ProtocolOptions& options,
                       const std::function<void(int, int, const TestResult&)>& on_fold) {
  if (options.protocol == Protocol::kHoldout) {
    if (test.size() == 0) throw std::invalid_argument("holdout needs a test set");
    std::unique_ptr<EvalModel> model = make(train, 0);
    TestResult r = testModel(*model, test, options.passes);
    if (on_fold) on_fold(0, 1, r);
    return r;
  }
  EvalData all = train;
  if (test.size() > 0) all.append(test);
  std::vector<Fold> folds;
  if (options.protocol == Protocol::kLeaveSubjectsOut) {
    if (distinctSubjects(all.subjects).size() < 2)
      throw std::invalid_argument(
          "leave-subjects-out needs at least two subjects (GRT files record none: use kfold)");
    folds = leaveSubjectsOutFolds(all.subjects, options.folds);
  } else {
    folds = stratifiedKFolds(all.labels(), options.folds, options.seed);
  }
  TestResult pooled;
  for (std::size_t f = 0; f < folds.size(); ++f) {
    const EvalData fold_train = all.subset(folds[f].train);
    const EvalData fold_test = all.subset(folds[f].test);
    std::unique_ptr<EvalModel> model = make(fold_train, static_cast<int>(f));
    TestResult r = testModel(*model, fold_test, options.passes);
    if (on_fold) on_fold(static_cast<int>(f), static_cast<int>(folds.size()), r);
    if (f == 0) {
      pooled = r;
    } else {
      pooled.pool(r);
    }
  }
  return pooled;
}

std::string formatAccuracyTimeTable(const std::vector<TestResult>& results) {
  if (results.empty()) return "";
  const std::vector<std::string>& names = results.front().matrix.classNames();
  std::string out = pad("class", 8) + pad("samples", 9);
  for (const TestResult& r : results) out += pad(r.classifier + " acc_%", 13) + pad("us", 10);
  out += "\n";
  for (std::size_t c = 0; c < names.size(); ++c) {
    const int ci = static_cast<int>(c);
    out += pad(names[c], 8) + pad(std::to_string(results.front().matrix.rowTotal(ci)), 9);
    for (const TestResult& r : results) {
      const std::size_t n = r.matrix.rowTotal(ci);
      out += pad(n ? fmt("%.2f", 100.0 * r.matrix.count(ci, ci) / n) : "-", 13) +
             pad(fmt("%.2f", r.class_us[c]), 10);
    }
    out += "\n";
  }
  out += pad("average", 8) + pad(std::to_string(results.front().matrix.total()), 9);
  for (const TestResult& r : results) {
    double sum = 0.0;
    int counted = 0;
    for (std::size_t c = 0; c < names.size(); ++c) {
      const std::size_t n = r.matrix.rowTotal(static_cast<int>(c));
      if (!n) continue;
      sum += 100.0 * r.matrix.count(static_cast<int>(c), static_cast<int>(c)) / n;
      ++counted;
    }
    out +=
        pad(fmt("%.2f", counted ? sum / counted : 0.0), 13) + pad(fmt("%.2f", r.usPerSample()), 10);
  }
  out += "\n" + pad("overall", 8) + pad("", 9);
  for (const TestResult& r : results)
    out += pad(fmt("%.2f", r.matrix.accuracyPercent()), 13) + pad("", 10);
  out +=
      "\n(accuracy: rejected samples count as wrong; us: microseconds per sample, each\n"
      " class' samples predicted as one batch, fastest of the passes)\n";
  return out;
}

}  // namespace sign_hand::eval
