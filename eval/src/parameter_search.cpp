#include "sign_hand/eval/parameter_search.h"

#include <algorithm>
#include <cstdio>
#include <sstream>
#include <stdexcept>

#include "sign_hand/eval/cross_validation.h"
#include "sign_hand/eval/experiment.h"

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

std::string pad(const std::string& s, std::size_t w) {
  return s.size() >= w ? s : std::string(w - s.size(), ' ') + s;
}

std::string fmt(const char* f, double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, f, v);
  return buf;
}

}  // namespace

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
                              unsigned seed, int timing_passes) {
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
  if (subjects >= 3) {
    protocol.protocol = Protocol::kLeaveSubjectsOut;
    protocol.folds = static_cast<int>(std::min<std::size_t>(folds, subjects));
    result.validation = "leave-subjects-out, " + std::to_string(protocol.folds) + " folds of " +
                        std::to_string(subjects) + " training subjects";
  } else {
    protocol.protocol = Protocol::kKFold;
    protocol.folds = folds;
    result.validation = "stratified " + std::to_string(folds) + "-fold (fewer than 3 subjects)";
  }

  bool any = false;
  double best = -1.0;
  for (const core::ClassifierParams& point : expandGrid(base, grid)) {
    SearchRow row;
    row.params = point;
    try {
      const ModelMaker make = [&](const EvalData& fold_train, int) {
        std::unique_ptr<EvalModel> m = makeEvalModel(classifier, point);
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
      constexpr double kTie = 1e-9;
      if (!any || row.label_accuracy_percent > best + kTie ||
          (row.label_accuracy_percent > best - kTie &&
           row.accuracy_percent > result.rows[result.best].accuracy_percent + kTie)) {
        best = row.label_accuracy_percent;
        result.best = result.rows.size();
      }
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
