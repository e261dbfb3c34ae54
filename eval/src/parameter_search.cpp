#include "sign_hand/eval/parameter_search.h"

#include <algorithm>
#include <cstdio>
#include <sstream>
#include <stdexcept>

#include "sign_hand/classifiers/classifier_registry.h"
#include "sign_hand/eval/cross_validation.h"
#include "sign_hand/eval/experiment.h"
#include "sign_hand/eval/text_cells.h"

namespace sign_hand::eval {
namespace {

std::vector<std::string> split(const std::string& s, char sep) {
  std::vector<std::string> out;
  std::stringstream in(s);
  std::string item;
  while (std::getline(in, item, sep))
    if (!item.empty()) out.push_back(item);
  return out;
}

// How simple a grid point is, compared key by key: a linear kernel before RBF, more
// neighbours before fewer, a smaller C (a softer margin) and a smaller RBF gamma before
// larger ones. <0: a is simpler, >0: b is, 0: neither.
int compareSimplicity(const core::ClassifierParams& a, const core::ClassifierParams& b) {
  const std::string ka = a.text("kernel", "linear"), kb = b.text("kernel", "linear");
  if (ka != kb) return ka == "linear" ? -1 : kb == "linear" ? 1 : 0;
  auto cmp = [&](const char* key, bool larger_is_simpler) {
    if (!a.has(key) || !b.has(key)) return 0;
    const double x = a.number(key, 0.0), y = b.number(key, 0.0);
    if (x == y) return 0;
    return (x > y) == larger_is_simpler ? -1 : 1;
  };
  for (const auto& [key, larger] : {std::pair<const char*, bool>{"k", true}, {"C", false}})
    if (const int c = cmp(key, larger)) return c;
  if (ka == "rbf")
    if (const int c = cmp("gamma", false)) return c;
  return 0;
}

}  // namespace

bool betterSearchRow(const SearchRow& a, const SearchRow& b) {
  constexpr double kTie = 1e-9;
  if (a.label_accuracy_percent > b.label_accuracy_percent + kTie) return true;
  if (a.label_accuracy_percent < b.label_accuracy_percent - kTie) return false;
  if (const int c = compareSimplicity(a.params, b.params)) return c < 0;
  return a.accuracy_percent > b.accuracy_percent + kTie;  // else the earlier point stays
}

ParamGrid defaultParamGrid(const std::string& c) {
  if (c == "svm")
    return {GridProduct{{{"kernel", {"linear"}}, {"C", {"0.1", "1", "10", "100"}}}},
            GridProduct{
                {{"kernel", {"rbf"}}, {"C", {"1", "10", "100"}}, {"gamma", {"0.1", "1", "10"}}}}};
  if (c == "knn") return {GridProduct{{{"k", {"1", "3", "5", "10", "20"}}}}};
  if (c == "anbc") return {GridProduct{{{"gamma", {"2", "5", "10", "20"}}}}};
  if (c == "dtw")
    return {GridProduct{{{"radius", {"0.1", "0.25", "0.5"}},
                         {"smoothing", {"1", "3", "5"}},
                         {"normalise", {"none", "offset", "znorm"}}}}};
  if (c == "hmm")
    return {GridProduct{{{"states", {"4", "7", "10"}}, {"symbols", {"10", "20", "30"}}}}};
  throw std::invalid_argument("no parameter grid for classifier '" + c + "'");
}

GridProduct parseGridProduct(const std::string& text) {
  GridProduct g;
  for (const std::string& item : split(text, ';')) {
    const std::size_t eq = item.find('=');
    if (eq == std::string::npos || eq == 0 || eq + 1 == item.size())
      throw std::invalid_argument("grid item '" + item + "': expected key=v1,v2,...");
    g.axes.emplace_back(item.substr(0, eq), split(item.substr(eq + 1), ','));
  }
  if (g.axes.empty()) throw std::invalid_argument("empty grid '" + text + "'");
  return g;
}

std::vector<core::ClassifierParams> expandGrid(const core::ClassifierParams& base,
                                               const ParamGrid& grid) {
  std::vector<core::ClassifierParams> out;
  for (const GridProduct& product : grid) {
    std::vector<core::ClassifierParams> points = {base};
    for (const auto& [key, values] : product.axes) {
      std::vector<core::ClassifierParams> next;
      for (const core::ClassifierParams& p : points)
        for (const std::string& v : values) {
          core::ClassifierParams q = p;
          q.set(key, v);
          next.push_back(q);
        }
      points = std::move(next);
    }
    out.insert(out.end(), points.begin(), points.end());
  }
  return out;
}

SearchResult searchParameters(const std::string& classifier, const core::ClassifierParams& base,
                              const ParamGrid& grid, const EvalData& train, int folds,
                              unsigned seed, int timing_passes, bool kfold) {
  SearchResult result;
  result.classifier = classifier;
  for (const GridProduct& product : grid)
    for (const auto& axis : product.axes)
      if (std::find(result.keys.begin(), result.keys.end(), axis.first) == result.keys.end())
        result.keys.push_back(axis.first);

  ProtocolOptions protocol;
  protocol.passes = timing_passes;
  protocol.seed = seed;
  const std::size_t subjects = distinctSubjects(train.subjects).size();
  if (!kfold) {
    // Validation on people the fold never trained on, even with two of them (two folds): a
    // k-fold over one person's samples rewards memorising settings (k = 1, large C).
    if (subjects < 2)
      throw std::invalid_argument(
          classifier +
          " parameter search: leave-subjects-out needs at least 2 training subjects (the "
          "training data have " +
          std::to_string(subjects) + "); ask for stratified k-fold explicitly");
    protocol.protocol = Protocol::kLeaveSubjectsOut;
    protocol.folds = static_cast<int>(std::min<std::size_t>(std::max(folds, 2), subjects));
    result.validation = "leave-subjects-out, " + std::to_string(protocol.folds) + " folds of " +
                        std::to_string(subjects) + " training subjects";
  } else {
    protocol.protocol = Protocol::kKFold;
    protocol.folds = folds;
    result.validation = "stratified " + std::to_string(folds) + "-fold (asked for)";
  }

  bool any = false;
  for (const core::ClassifierParams& point : expandGrid(base, grid)) {
    SearchRow row;
    row.params = point;
    try {
      // The score ignores rejection: the fold models skip its calibration.
      core::ClassifierParams fit_point = point;
      fit_point.set("rejection", core::kRejectionThesis);
      const ModelMaker make = [&](const EvalData& fold_train, int) {
        std::unique_ptr<EvalModel> m = makeEvalModel(classifier, fit_point);
        m->train(fold_train);
        return m;
      };
      EvalData no_test;
      no_test.dynamic = train.dynamic;
      const TestResult r = runProtocol(make, train, no_test, protocol);
      row.label_accuracy_percent = r.labelAccuracyPercent();
      row.accuracy_percent = r.matrix.accuracyPercent();
      row.us_per_sample = r.usPerSample();
      row.rejected = r.matrix.rejected();
      row.tested = r.matrix.total();
      if (!any || betterSearchRow(row, result.rows[result.best])) result.best = result.rows.size();
      any = true;
    } catch (const std::exception& e) {
      row.error = e.what();
    }
    result.rows.push_back(std::move(row));
  }
  if (!any) {
    std::string why = result.rows.empty() ? "empty grid" : result.rows.front().error;
    throw std::invalid_argument(classifier +
                                " parameter search: no grid point could be "
                                "trained (" +
                                why + ")");
  }
  return result;
}

std::string formatSearchTable(const SearchResult& r) {
  std::string out = "  ";
  for (const std::string& k : r.keys) out += pad(k, 11);
  out += pad("label_%", 10) + pad("acc_%", 9) + pad("us", 9) + pad("rejected", 10) + "\n";
  for (std::size_t i = 0; i < r.rows.size(); ++i) {
    const SearchRow& row = r.rows[i];
    out += i == r.best ? "* " : "  ";
    for (const std::string& k : r.keys) out += pad(row.params.text(k, "-"), 11);
    if (!row.error.empty()) {
      out += "  failed: " + row.error + "\n";
      continue;
    }
    out += pad(fmt("%.2f", row.label_accuracy_percent), 10) +
           pad(fmt("%.2f", row.accuracy_percent), 9) + pad(fmt("%.2f", row.us_per_sample), 9) +
           pad(std::to_string(row.rejected), 10) + "\n";
  }
  out += "  (" + r.validation +
         "; label_%: predicted label right, rejected or not (the "
         "score); acc_%: rejected counted wrong; * chosen: " +
         r.bestParams().str() + ")\n";
  return out;
}

}  // namespace sign_hand::eval
