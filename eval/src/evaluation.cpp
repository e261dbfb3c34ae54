#include "sign_hand/eval/evaluation.h"

#include "sign_hand/eval/text_cells.h"

#include <algorithm>
#include <cstdio>
#include <stdexcept>

namespace sign_hand::eval {
namespace {

std::string format(const char* fmt, double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, fmt, v);
  return buf;
}

double percent(std::size_t num, std::size_t den) { return den ? 100.0 * num / den : 0.0; }

}  // namespace

ConfusionMatrix::ConfusionMatrix(std::vector<std::string> class_names)
    : names_(std::move(class_names)),
      counts_(names_.size() * names_.size(), 0),
      rejected_(names_.size(), 0) {}

void ConfusionMatrix::add(int truth, const core::Prediction& p) { add(truth, p.label, p.rejected); }

void ConfusionMatrix::add(int truth, int predicted, bool rejected) {
  const int n = static_cast<int>(names_.size());
  if (truth < 0 || truth >= n) throw std::out_of_range("confusion matrix: true class out of range");
  if (rejected) {
    ++rejected_[truth];
    return;
  }
  if (predicted < 0 || predicted >= n)
    throw std::out_of_range("confusion matrix: predicted class out of range");
  ++counts_[static_cast<std::size_t>(truth) * n + predicted];
}

std::vector<int> ConfusionMatrix::rowsOrAll(const std::vector<int>& rows) const {
  if (!rows.empty()) return rows;
  std::vector<int> all(names_.size());
  for (std::size_t i = 0; i < all.size(); ++i) all[i] = static_cast<int>(i);
  return all;
}

std::size_t ConfusionMatrix::count(int truth, int predicted) const {
  return counts_[static_cast<std::size_t>(truth) * names_.size() + predicted];
}

std::size_t ConfusionMatrix::rowRejected(int truth) const { return rejected_[truth]; }

std::size_t ConfusionMatrix::rowTotal(int truth) const {
  std::size_t t = rejected_[truth];
  for (std::size_t p = 0; p < names_.size(); ++p) t += count(truth, static_cast<int>(p));
  return t;
}

std::size_t ConfusionMatrix::total(const std::vector<int>& rows) const {
  std::size_t t = 0;
  for (int r : rowsOrAll(rows)) t += rowTotal(r);
  return t;
}

std::size_t ConfusionMatrix::rejected(const std::vector<int>& rows) const {
  std::size_t t = 0;
  for (int r : rowsOrAll(rows)) t += rejected_[r];
  return t;
}

std::size_t ConfusionMatrix::correct(const std::vector<int>& rows) const {
  std::size_t t = 0;
  for (int r : rowsOrAll(rows)) t += count(r, r);
  return t;
}

double ConfusionMatrix::accuracyPercent(const std::vector<int>& rows) const {
  return percent(correct(rows), total(rows));
}

double ConfusionMatrix::acceptedAccuracyPercent(const std::vector<int>& rows) const {
  return percent(correct(rows), total(rows) - rejected(rows));
}

std::string ConfusionMatrix::formatAccuracyTable(const std::vector<int>& rows_in) const {
  const std::vector<int> rows = rowsOrAll(rows_in);
  std::string out = "  class   samples  accuracy_%  rejected\n";
  double sum = 0.0;
  int counted = 0;
  for (int r : rows) {
    const std::size_t n = rowTotal(r);
    const double acc = percent(count(r, r), n);
    if (n) {
      sum += acc;
      ++counted;
    }
    out += "  " + pad(names_[r], 5) + pad(std::to_string(n), 10) +
           pad(n ? format("%.2f", acc) : "-", 12) + pad(std::to_string(rejected_[r]), 10) + "\n";
  }
  out += "  average of classes: " + format("%.2f", counted ? sum / counted : 0.0) + " %\n";
  out += "  overall: " + format("%.2f", accuracyPercent(rows)) + " % of " +
         std::to_string(total(rows)) + " (rejected " + std::to_string(rejected(rows)) +
         "; among accepted " + format("%.2f", acceptedAccuracyPercent(rows)) + " %)\n";
  return out;
}

std::string ConfusionMatrix::formatConfusion(const std::vector<int>& rows_in) const {
  const std::vector<int> rows = rowsOrAll(rows_in);
  std::size_t width = 6;
  for (int r : rows) width = std::max(width, names_[r].size() + 2);
  // Is anything predicted outside the shown classes?
  bool other_used = false;
  for (int r : rows)
    for (std::size_t p = 0; p < names_.size(); ++p)
      if (std::find(rows.begin(), rows.end(), static_cast<int>(p)) == rows.end() &&
          count(r, static_cast<int>(p)))
        other_used = true;
  bool rejected_used = rejected(rows) > 0;

  std::string out = pad("orig\\pred", 10);
  for (int c : rows) out += pad(names_[c], width);
  if (other_used) out += pad("other", width + 1);
  if (rejected_used) out += pad("rejected", width + 3);
  out += "\n";
  for (int r : rows) {
    const std::size_t n = rowTotal(r);
    out += pad(names_[r], 10);
    auto cell = [&](std::size_t k, std::size_t w) {
      out += pad(k && n ? format("%.3f", static_cast<double>(k) / n) : "", w);
    };
    std::size_t other = 0;
    for (std::size_t p = 0; p < names_.size(); ++p)
      if (std::find(rows.begin(), rows.end(), static_cast<int>(p)) == rows.end())
        other += count(r, static_cast<int>(p));
    for (int c : rows) cell(count(r, c), width);
    if (other_used) cell(other, width + 1);
    if (rejected_used) cell(rejected_[r], width + 3);
    out += "\n";
  }
  return out;
}

}  // namespace sign_hand::eval
