#include "sign_hand/eval/markdown_report.h"

#include <cstdio>

#include "sign_hand/classifiers/classifier_registry.h"
#include "sign_hand/eval/text_cells.h"
#include "sign_hand/eval/thesis_results.h"

namespace sign_hand::eval {
namespace {

std::string classifierTitle(const std::string& c) { return core::classifierReportName(c); }

double rowAccuracy(const ConfusionMatrix& m, int c) {
  const std::size_t n = m.rowTotal(c);
  return n ? 100.0 * m.count(c, c) / n : 0.0;
}

double classAverage(const ConfusionMatrix& m) {
  double sum = 0.0;
  int k = 0;
  for (std::size_t c = 0; c < m.classNames().size(); ++c)
    if (m.rowTotal(static_cast<int>(c))) {
      sum += rowAccuracy(m, static_cast<int>(c));
      ++k;
    }
  return k ? sum / k : 0.0;
}

// Shared by the accuracy and time tables: `value(result, class)` and the thesis' value.
template <class Ours, class Theirs>
std::string sideBySide(const std::vector<TestResult>& results, const std::string& experiment,
                       const std::string& unit, Ours ours, Theirs theirs,
                       double (*ours_avg)(const TestResult&),
                       double (*theirs_avg)(const ThesisResult&), bool overall) {
  if (results.empty()) return "";
  std::vector<const ThesisResult*> thesis;
  for (const TestResult& r : results)
    thesis.push_back(experiment.empty() ? nullptr : findThesisResult(experiment, r.classifier));
  std::vector<std::vector<std::string>> rows;
  std::vector<std::string> header = {"class", "samples"};
  for (std::size_t i = 0; i < results.size(); ++i) {
    header.push_back(classifierTitle(results[i].classifier) + " " + unit);
    if (thesis[i]) header.push_back("thesis " + thesis[i]->table);
  }
  rows.push_back(header);
  const std::vector<std::string>& names = results.front().matrix.classNames();
  for (std::size_t c = 0; c < names.size(); ++c) {
    std::vector<std::string> row = {
        names[c], std::to_string(results.front().matrix.rowTotal(static_cast<int>(c)))};
    for (std::size_t i = 0; i < results.size(); ++i) {
      row.push_back(ours(results[i], static_cast<int>(c)));
      if (thesis[i]) {
        const ThesisClassResult* t = thesis[i]->find(names[c]);
        row.push_back(t ? theirs(*thesis[i], *t) : "-");
      }
    }
    rows.push_back(row);
  }
  std::vector<std::string> avg = {"**average**", std::to_string(results.front().matrix.total())};
  for (std::size_t i = 0; i < results.size(); ++i) {
    avg.push_back("**" + fmt("%.2f", ours_avg(results[i])) + "**");
    if (thesis[i]) avg.push_back("**" + fmt("%.2f", theirs_avg(*thesis[i])) + "**");
  }
  rows.push_back(avg);
  if (overall) {
    std::vector<std::string> all = {"overall", ""};
    for (std::size_t i = 0; i < results.size(); ++i) {
      all.push_back(fmt("%.2f", results[i].matrix.accuracyPercent()));
      if (thesis[i]) all.push_back("");
    }
    rows.push_back(all);
  }
  return markdownTable(rows);
}

}  // namespace

std::string markdownTable(const std::vector<std::vector<std::string>>& rows) {
  std::string out;
  for (std::size_t r = 0; r < rows.size(); ++r) {
    out += "|";
    for (const std::string& cell : rows[r]) out += " " + cell + " |";
    out += "\n";
    if (r == 0) {
      out += "|";
      for (std::size_t c = 0; c < rows[0].size(); ++c) out += c == 0 ? "---|" : "--:|";
      out += "\n";
    }
  }
  return out;
}

std::string markdownAccuracyTable(const std::vector<TestResult>& results,
                                  const std::string& experiment) {
  return sideBySide(
      results, experiment, "%",
      [](const TestResult& r, int c) {
        return r.matrix.rowTotal(c) ? fmt("%.2f", rowAccuracy(r.matrix, c)) : std::string("-");
      },
      [](const ThesisResult&, const ThesisClassResult& t) {
        return fmt("%.2f", t.accuracy_percent);
      },
      [](const TestResult& r) { return classAverage(r.matrix); },
      [](const ThesisResult& t) { return t.average_percent; }, true);
}

std::string markdownTimeTable(const std::vector<TestResult>& results,
                              const std::string& experiment) {
  return sideBySide(
      results, experiment, "µs",
      [](const TestResult& r, int c) { return fmt("%.2f", r.class_us[c]); },
      [](const ThesisResult& th, const ThesisClassResult& t) {
        return fmt("%.1f", th.timePerSampleUs(t.time_ms));
      },
      [](const TestResult& r) { return r.usPerSample(); },
      [](const ThesisResult& t) { return t.averageUsPerSample(); }, false);
}

std::string markdownConfusion(const ConfusionMatrix& m) {
  const std::vector<std::string>& names = m.classNames();
  const int n = static_cast<int>(names.size());
  const bool rej = m.rejected() > 0;
  std::vector<std::vector<std::string>> rows;
  std::vector<std::string> header = {"orig \\ pred"};
  for (const std::string& s : names) header.push_back(s);
  if (rej) header.push_back("rejected");
  rows.push_back(header);
  for (int r = 0; r < n; ++r) {
    const std::size_t total = m.rowTotal(r);
    std::vector<std::string> row = {"**" + names[r] + "**"};
    auto cell = [&](std::size_t k) {
      return k && total ? fmt("%.3f", static_cast<double>(k) / total) : std::string();
    };
    for (int c = 0; c < n; ++c) row.push_back(cell(m.count(r, c)));
    if (rej) row.push_back(cell(m.rowRejected(r)));
    rows.push_back(row);
  }
  return markdownTable(rows);
}

std::string markdownSection(const ReportSection& s) {
  std::string out = "## " + s.heading + "\n\n";
  for (const std::string& n : s.notes) out += n + "\n\n";
  if (!s.results.empty()) {
    out +=
        "Accuracy per class, % (rejected samples count as wrong; thesis beside each "
        "classifier):\n\n" +
        markdownAccuracyTable(s.results, s.experiment) +
        "\nPrediction time, µs per sample (the thesis timed batches of 200 postures or 20 "
        "gestures on its PC; ours is the fastest of repeated batch passes on this "
        "machine):\n\n" +
        markdownTimeTable(s.results, s.experiment) + "\n";
  }
  for (const TestResult& r : s.results) {
    const ThesisResult* t =
        s.experiment.empty() ? nullptr : findThesisResult(s.experiment, r.classifier);
    out += "Confusion matrix, " + classifierTitle(r.classifier) + " — " + r.description;
    if (t && !t->confusion_table.empty()) out += " (cf. thesis " + t->confusion_table + ")";
    out += ":\n\n" + markdownConfusion(r.matrix) + "\n";
    if (t)
      out += "Thesis (" + (t->confusion_table.empty() ? t->table : t->confusion_table) +
             "), off-diagonal: " + t->confusion_note + ".\n\n";
  }
  for (const std::string& f : s.figures) {
    const std::size_t slash = f.find_last_of('/');
    out += "![" + (slash == std::string::npos ? f : f.substr(slash + 1)) + "](" + f + ")\n\n";
  }
  for (const auto& [caption, text] : s.blocks) out += caption + "\n\n```\n" + text + "```\n\n";
  return out;
}

}  // namespace sign_hand::eval
