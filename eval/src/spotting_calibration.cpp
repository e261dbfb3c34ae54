#include "sign_hand/eval/spotting_calibration.h"

#include <algorithm>
#include <cmath>
#include <cstdarg>
#include <cstdio>
#include <limits>
#include <stdexcept>

#include "sign_hand/eval/cross_validation.h"

namespace sign_hand::eval {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

bool matches(std::int64_t a_first, std::int64_t a_last, const FrameSpan& b) {
  const std::int64_t overlap =
      std::min(a_last, b.last_frame_id) - std::max(a_first, b.first_frame_id) + 1;
  return overlap >= 0.5 * static_cast<double>(std::min(a_last - a_first + 1, b.length()));
}

bool touches(std::int64_t a_first, std::int64_t a_last, const FrameSpan& b) {
  return std::min(a_last, b.last_frame_id) >= std::max(a_first, b.first_frame_id);
}

// The q-quantile (0..1) of sorted finite values, by linear interpolation.
double quantile(const std::vector<double>& sorted, double q) {
  if (sorted.empty()) return 0.0;
  const double at = q * static_cast<double>(sorted.size() - 1);
  const std::size_t i = static_cast<std::size_t>(std::floor(at));
  if (i + 1 >= sorted.size()) return sorted.back();
  return sorted[i] + (at - static_cast<double>(i)) * (sorted[i + 1] - sorted[i]);
}

std::string format(const char* f, ...) __attribute__((format(printf, 1, 2)));
std::string format(const char* f, ...) {
  char buf[256];
  va_list args;
  va_start(args, f);
  std::vsnprintf(buf, sizeof buf, f, args);
  va_end(args);
  return buf;
}

}  // namespace

void SpottingEvidence::add(const SpottingEvidence& o) {
  if (own.size() < o.own.size()) own.resize(o.own.size());
  if (foreign.size() < o.foreign.size()) foreign.resize(o.foreign.size());
  for (std::size_t c = 0; c < o.own.size(); ++c)
    own[c].insert(own[c].end(), o.own[c].begin(), o.own[c].end());
  for (std::size_t c = 0; c < o.foreign.size(); ++c)
    foreign[c].insert(foreign[c].end(), o.foreign[c].begin(), o.foreign[c].end());
}

SpottingEvidence collectSpottingEvidence(std::shared_ptr<const core::DtwClassifier> model,
                                         const core::GestureSpotterOptions& options,
                                         const SpottingSession& session) {
  struct Window {
    std::int64_t first, last;
    double first_stamp;
    int label;
    double z;
  };
  std::vector<Window> windows;
  core::GestureSpotter spotter(model, options);
  spotter.setWindowObserver([&](const core::SpotterWindow& w) {
    const core::DtwPrediction& p = *w.prediction;
    if (p.label < 0) return;
    const double mu = model->classMeanDistance(p.label);
    const double sigma = model->classDistanceDeviation(p.label);
    const double z = sigma > 0.0 ? (p.distance - mu) / sigma : (p.distance <= mu ? -kInf : kInf);
    windows.push_back({w.first_frame_id, w.last_frame_id, w.first_stamp, p.label, z});
  });
  for (const core::HandFrame& f : session.frames) spotter.process(f);

  const std::vector<std::string>& names = model->classNames();
  const std::size_t classes = names.size();
  SpottingEvidence out;
  out.own.resize(classes);
  out.foreign.resize(classes);
  std::vector<int> gesture_class;
  for (const FrameSpan& g : session.gestures) {
    const auto it = std::find(names.begin(), names.end(), g.label);
    gesture_class.push_back(it == names.end() ? -1 : static_cast<int>(it - names.begin()));
  }
  // Each gesture's last stamp: a window reaching back into a reported gesture by more than the
  // spotter's refractory overlap is ignored by it (a gesture before is, nearly always, reported).
  std::vector<double> gesture_end;
  for (const FrameSpan& g : session.gestures) {
    const auto it =
        std::lower_bound(session.frames.begin(), session.frames.end(), g.last_frame_id,
                         [](const core::HandFrame& f, std::int64_t id) { return f.frame_id < id; });
    gesture_end.push_back(it != session.frames.end() ? it->stamp : kInf);
  }
  for (std::size_t k = 0; k < session.gestures.size(); ++k) {
    const int c = gesture_class[k];
    if (c < 0) continue;
    double best = kInf;
    for (const Window& w : windows)
      if (w.label == c && matches(w.first, w.last, session.gestures[k])) best = std::min(best, w.z);
    out.own[static_cast<std::size_t>(c)].push_back(best);
  }
  // Foreign events: runs of overlapping windows won by c that touch no gesture of c.
  std::sort(windows.begin(), windows.end(),
            [](const Window& a, const Window& b) { return a.first < b.first; });
  for (std::size_t c = 0; c < classes; ++c) {
    std::int64_t run_last = std::numeric_limits<std::int64_t>::min();
    double run_best = kInf;
    bool in_run = false;
    for (const Window& w : windows) {
      if (w.label != static_cast<int>(c)) continue;
      bool on_gesture = false;
      for (std::size_t k = 0; k < session.gestures.size() && !on_gesture; ++k)
        on_gesture = touches(w.first, w.last, session.gestures[k]) &&
                     (matches(w.first, w.last, session.gestures[k]) ||
                      w.first_stamp < gesture_end[k] - options.refractory_overlap_s ||
                      (gesture_class[k] == static_cast<int>(c) &&
                       w.first < session.gestures[k].first_frame_id));
      if (on_gesture) continue;
      if (in_run && w.first > run_last) {
        out.foreign[c].push_back(run_best);
        run_best = kInf;
        in_run = false;
      }
      in_run = true;
      run_best = std::min(run_best, w.z);
      run_last = std::max(run_last, w.last);
    }
    if (in_run) out.foreign[c].push_back(run_best);
  }
  return out;
}

double chooseSpottingGamma(std::vector<double> own, std::vector<double> foreign,
                           const SpottingGammaOptions& options) {
  std::sort(own.begin(), own.end());
  std::sort(foreign.begin(), foreign.end());
  // Candidates: every finite value (accepting it); errors at g: own above g, foreign at or below.
  std::vector<double> candidates;
  for (double v : own)
    if (std::isfinite(v)) candidates.push_back(v);
  for (double v : foreign)
    if (std::isfinite(v)) candidates.push_back(v);
  candidates.push_back(options.min_gamma);
  std::sort(candidates.begin(), candidates.end());
  auto errors = [&](double g) {
    const long missed = static_cast<long>(own.end() - std::upper_bound(own.begin(), own.end(), g));
    const long falses =
        static_cast<long>(std::upper_bound(foreign.begin(), foreign.end(), g) - foreign.begin());
    return missed + falses;
  };
  double best = options.min_gamma;
  long best_errors = errors(best);
  for (double g : candidates) {
    if (g < options.min_gamma) continue;
    const long e = errors(g);
    if (e < best_errors) best = g, best_errors = e;
  }
  // Padded towards the next foreign value (never reaching it).
  const auto next = std::upper_bound(foreign.begin(), foreign.end(), best);
  std::vector<double> finite_own;
  for (double v : own)
    if (std::isfinite(v)) finite_own.push_back(v);
  double pad = options.pad_share * (quantile(finite_own, 0.9) - quantile(finite_own, 0.1));
  if (next != foreign.end()) pad = std::min(pad, 0.5 * (*next - best));
  return std::max(options.min_gamma, best + std::max(0.0, pad));
}

core::RejectionCalibration SpottingGammaCalibration::record() const {
  core::RejectionCalibration r;
  r.method = "calibrated";
  r.target_frr = 0.0;  // no gesture missed and no false event: their sum is minimised
  long n = 0, m = 0;
  for (std::size_t c = 0; c < own.size(); ++c) n += own[c], m += missed[c];
  r.heldout_frr = n > 0 ? static_cast<double>(m) / static_cast<double>(n) : 0.0;
  r.validation = "spotting " + validation;
  return r;
}

std::string SpottingGammaCalibration::summary() const {
  std::string s = "rejection calibrated on spotted windows (" + validation +
                  "): gamma per class, held-out gestures missed and false events accepted\n";
  long n = 0, m = 0, f = 0, e = 0;
  for (std::size_t c = 0; c < class_names.size(); ++c) {
    s += format("  %-8s gamma %6.3f  gestures %4d missed %3d  false events %4d accepted %3d\n",
                class_names[c].c_str(), gamma[c], own[c], missed[c], foreign[c], falses[c]);
    n += own[c], m += missed[c], f += foreign[c], e += falses[c];
  }
  s +=
      format("  all      held-out gestures %ld missed %ld (%.2f %%), false events %ld accepted %ld",
             n, m, n ? 100.0 * m / n : 0.0, f, e);
  return s;
}

SpottingGammaCalibration calibrateSpottingGamma(
    const core::DtwOptions& dtw, const core::GestureDataset& train,
    const std::vector<std::string>& subjects, const core::GestureSpotterOptions& spotter,
    const std::function<std::vector<SpottingSession>(const std::string& subject)>& sessions,
    const SpottingGammaOptions& options) {
  const std::vector<std::string> people = distinctSubjects(subjects);
  if (subjects.size() != train.size() || people.size() < 2)
    throw std::invalid_argument(
        "spotting calibration: needs a subject per training sample and at least 2 subjects");
  const int folds = std::clamp(options.folds, 2, static_cast<int>(people.size()));
  core::DtwOptions fixed = dtw;
  fixed.choose_normalisation = fixed.choose_resampling = false;
  SpottingEvidence evidence;
  int session_count = 0;
  for (const Fold& fold : leaveSubjectsOutFolds(subjects, folds)) {
    auto model = std::make_shared<core::DtwClassifier>(fixed);
    model->train(subsetGestureDataset(train, fold.train));
    std::vector<std::string> held;
    for (std::size_t i : fold.test) held.push_back(subjects[i]);
    for (const std::string& who : distinctSubjects(held))
      for (const SpottingSession& s : sessions(who)) {
        evidence.add(collectSpottingEvidence(model, spotter, s));
        ++session_count;
      }
  }
  SpottingGammaCalibration out;
  out.evidence = evidence;
  out.class_names = train.class_names;
  out.validation = "leave-subjects-out " + std::to_string(folds) + " folds of " +
                   std::to_string(people.size()) + " subjects, " + std::to_string(session_count) +
                   " sessions";
  evidence.own.resize(train.class_names.size());
  evidence.foreign.resize(train.class_names.size());
  for (std::size_t c = 0; c < train.class_names.size(); ++c) {
    const std::vector<double>& own = evidence.own[c];
    const std::vector<double>& foreign = evidence.foreign[c];
    const double g = chooseSpottingGamma(own, foreign, options);
    out.gamma.push_back(g);
    out.own.push_back(static_cast<int>(own.size()));
    out.foreign.push_back(static_cast<int>(foreign.size()));
    out.missed.push_back(static_cast<int>(
        std::count_if(own.begin(), own.end(), [&](double v) { return !(v <= g); })));
    out.falses.push_back(static_cast<int>(
        std::count_if(foreign.begin(), foreign.end(), [&](double v) { return v <= g; })));
  }
  return out;
}

}  // namespace sign_hand::eval
