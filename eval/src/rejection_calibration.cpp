#include "sign_hand/eval/rejection_calibration.h"

#include "sign_hand/eval/text_cells.h"

#include <cmath>
#include <cstdio>
#include <stdexcept>

namespace sign_hand::eval {
namespace {

double balancedError(const OpenSetRates& r) { return r.farPercent() + 100.0 - r.accuracyPercent(); }

}  // namespace

OpenSetRates openSetRates(const std::vector<EvalOutcome>& known,
                          const std::vector<int>& known_labels,
                          const std::vector<EvalOutcome>& unknown) {
  if (known.size() != known_labels.size())
    throw std::invalid_argument("open-set rates: outcomes and labels differ in number");
  OpenSetRates r;
  r.known = known.size();
  r.unknown = unknown.size();
  for (std::size_t i = 0; i < known.size(); ++i) {
    if (known[i].rejected || known[i].label < 0)
      ++r.known_rejected;
    else if (known[i].label != known_labels[i])
      ++r.known_wrong;
  }
  for (const EvalOutcome& o : unknown)
    if (!o.rejected && o.label >= 0) ++r.unknown_accepted;
  return r;
}

OpenSetRates measureOpenSet(EvalModel& model, const EvalData& known, const EvalData& unknown) {
  std::vector<EvalOutcome> k(known.size()), u(unknown.size());
  for (std::size_t i = 0; i < known.size(); ++i) k[i] = model.predict(known, i);
  for (std::size_t i = 0; i < unknown.size(); ++i) u[i] = model.predict(unknown, i);
  return openSetRates(k, known.labels(), u);
}

std::size_t chooseOperatingPoint(const std::vector<CalibrationRow>& rows, bool higher_rejects_more,
                                 double max_far) {
  if (rows.empty()) throw std::invalid_argument("calibration: no thresholds");
  // "Rejects less" as a tie-break: the smaller value when higher values reject more.
  auto rejectsLess = [&](const CalibrationRow& a, const CalibrationRow& b) {
    return higher_rejects_more ? a.value < b.value : a.value > b.value;
  };
  constexpr double kTie = 1e-9;
  long best = -1;
  if (max_far >= 0.0) {
    for (std::size_t i = 0; i < rows.size(); ++i) {
      if (rows[i].rates.farPercent() > max_far + kTie) continue;
      if (best < 0) {
        best = static_cast<long>(i);
        continue;
      }
      const double a = rows[i].rates.accuracyPercent(), b = rows[best].rates.accuracyPercent();
      if (a > b + kTie || (std::fabs(a - b) <= kTie && rejectsLess(rows[i], rows[best])))
        best = static_cast<long>(i);
    }
    if (best >= 0) return static_cast<std::size_t>(best);
  }
  best = 0;
  for (std::size_t i = 1; i < rows.size(); ++i) {
    const double a = balancedError(rows[i].rates), b = balancedError(rows[best].rates);
    if (a < b - kTie || (std::fabs(a - b) <= kTie && rejectsLess(rows[i], rows[best])))
      best = static_cast<long>(i);
  }
  return static_cast<std::size_t>(best);
}

CalibrationResult calibrateRejection(EvalModel& model, const EvalData& known,
                                     const EvalData& unknown, std::vector<double> grid,
                                     double max_far) {
  if (known.size() == 0) throw std::invalid_argument("calibration: no known validation samples");
  if (unknown.size() == 0) throw std::invalid_argument("calibration: no unknown samples");
  CalibrationResult result;
  result.knob = model.rejectionKnob();
  result.max_far = max_far;
  if (grid.empty()) grid = result.knob.grid;
  for (double v : grid) {
    model.setRejection(v);
    result.rows.push_back({v, measureOpenSet(model, known, unknown)});
  }
  result.chosen = chooseOperatingPoint(result.rows, result.knob.higher_rejects_more, max_far);
  model.setRejection(result.chosenValue());
  return result;
}

std::string formatCalibrationTable(const CalibrationResult& r) {
  std::string out = "  " + pad(r.knob.key, 11) + pad("FAR_%", 9) + pad("FRR_%", 9) +
                    pad("error_%", 9) + pad("acc_%", 9) + "\n";
  for (std::size_t i = 0; i < r.rows.size(); ++i) {
    const OpenSetRates& s = r.rows[i].rates;
    out += (i == r.chosen ? "* " : "  ") + pad(fmt("%g", r.rows[i].value), 11) +
           pad(fmt("%.2f", s.farPercent()), 9) + pad(fmt("%.2f", s.frrPercent()), 9) +
           pad(fmt("%.2f", s.errorPercent()), 9) + pad(fmt("%.2f", s.accuracyPercent()), 9) + "\n";
  }
  const OpenSetRates& c = r.rows.at(r.chosen).rates;
  out += "  (" + r.knob.meaning + "; " + std::to_string(c.known) + " known and " +
         std::to_string(c.unknown) + " unknown validation samples; * chosen " +
         (r.max_far >= 0 ? "the most accurate with FAR <= " + fmt("%g", r.max_far) + " %"
                         : std::string("by the least FAR + (100 - accuracy)")) +
         ")\n";
  return out;
}

}  // namespace sign_hand::eval
