// train_gestures: the dynamic-gesture training and evaluation of thesis 5.2-5.6, from gesture
// frame files (simulate gestures) to a model file and the tables of thesis 5.6.
//
//   rosrun sign_hand train_gestures --train train.csv[,more.csv] --test test.csv [--out FILE]
//       [--classifier dtw|hmm] [--normalise none|offset|znorm] [--templates medoid|all]
//       [--radius 0.25] [--smoothing 5] [--gamma 0.25]                      (DTW)
//       [--symbols 20] [--states 10] [--dhmm-threshold 0.2] [--seed 1]     (DHMM)
//       [--no-rejection] [--max-messages 10]
//
// Defaults are the thesis' parameters (5.6; dtw_classifier.h, dhmm_classifier.h). Prints what
// the pre-processing dropped and why, per-class accuracy and prediction time as thesis Table
// 5.2, the confusion matrix as Tables 5.3/5.4 (rows original, columns predicted), and ends
// with machine-readable lines:
//   accuracy_percent: X        (rejected test samples count as wrong)
//   predict_us_per_sample: Y
//   rejected: N
//   n_test: M
// Exit status: 0 success, 1 bad usage, 2 unreadable input or unusable data.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <map>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "sign_hand/classifiers/classifier_registry.h"
#include "sign_hand/eval/evaluation.h"
#include "sign_hand/data/frame_file.h"
#include "sign_hand/dynamic/dhmm_classifier.h"
#include "sign_hand/dynamic/dtw_classifier.h"
#include "sign_hand/data/gesture_samples.h"

using namespace sign_hand::core;
using namespace sign_hand::eval;

namespace {

struct UsageError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

struct Args {
  std::vector<std::string> train, test;
  std::string out;
  std::string classifier = "dtw";
  DtwOptions dtw;
  DhmmOptions dhmm;
  std::size_t max_messages = 10;
};

std::vector<std::string> splitList(const std::string& s) {
  std::vector<std::string> out;
  std::stringstream in(s);
  std::string item;
  while (std::getline(in, item, ','))
    if (!item.empty()) out.push_back(item);
  return out;
}

double number(const std::string& opt, const std::string& v) {
  char* end = nullptr;
  const double x = std::strtod(v.c_str(), &end);
  if (v.empty() || *end != '\0') throw UsageError(opt + ": not a number '" + v + "'");
  return x;
}

int integer(const std::string& opt, const std::string& v) {
  const double x = number(opt, v);
  if (x != static_cast<int>(x)) throw UsageError(opt + ": not an integer '" + v + "'");
  return static_cast<int>(x);
}

Args parseArgs(int argc, char** argv) {
  Args a;
  for (int i = 1; i < argc; ++i) {
    const std::string opt = argv[i];
    if (opt == "--no-rejection") {
      a.dtw.null_rejection = false;
      a.dhmm.null_rejection = false;
      continue;
    }
    if (i + 1 >= argc) throw UsageError("unknown option or missing value: " + opt);
    const std::string v = argv[++i];
    if (opt == "--train") a.train = splitList(v);
    else if (opt == "--test") a.test = splitList(v);
    else if (opt == "--out") a.out = v;
    else if (opt == "--classifier") a.classifier = v;
    else if (opt == "--normalise") {
      if (v == "none") a.dtw.normalisation = SeriesNormalisation::kNone;
      else if (v == "offset") a.dtw.normalisation = SeriesNormalisation::kOffsetFirstFrame;
      else if (v == "znorm") a.dtw.normalisation = SeriesNormalisation::kZNormalise;
      else throw UsageError("--normalise: expected none, offset or znorm, got '" + v + "'");
    } else if (opt == "--templates") {
      if (v == "medoid") a.dtw.templates = DtwTemplateSelection::kClassMedoid;
      else if (v == "all") a.dtw.templates = DtwTemplateSelection::kAllSamples;
      else throw UsageError("--templates: expected medoid or all, got '" + v + "'");
    } else if (opt == "--radius") a.dtw.radius = number(opt, v);
    else if (opt == "--smoothing") a.dtw.smoothing_factor = integer(opt, v);
    else if (opt == "--gamma") a.dtw.rejection_gamma = number(opt, v);
    else if (opt == "--symbols") a.dhmm.symbols = integer(opt, v);
    else if (opt == "--states") a.dhmm.states = integer(opt, v);
    else if (opt == "--dhmm-threshold") a.dhmm.rejection_threshold = number(opt, v);
    else if (opt == "--seed") a.dhmm.seed = static_cast<std::uint32_t>(integer(opt, v));
    else if (opt == "--max-messages") a.max_messages = static_cast<std::size_t>(integer(opt, v));
    else throw UsageError("unknown option " + opt);
  }
  if (a.train.empty() || a.test.empty()) throw UsageError("--train and --test are required");
  // The registry's gesture classifiers, by CLI name or alias ("dhmm" is the HMM's old name).
  const std::vector<std::string> gestures = classifierNames(ClassifierKind::kGesture);
  try {
    a.classifier = findClassifier(a.classifier).name;
  } catch (const std::invalid_argument&) {
    a.classifier.clear();
  }
  if (std::find(gestures.begin(), gestures.end(), a.classifier) == gestures.end())
    throw UsageError("--classifier: expected " + joinClassifierNames(gestures));
  return a;
}

PreparedGestures load(const char* role, const std::vector<std::string>& paths,
                      const std::vector<std::string>& classes, std::size_t max_messages) {
  std::vector<LabelledFrame> rows;
  for (const std::string& path : paths) {
    FrameFileReadResult r = readFrameFile(path);
    std::printf("%s file %s: %zu rows, %zu rows dropped\n", role, path.c_str(), r.rows_read, r.rows_dropped);
    for (const std::string& e : r.errors) std::printf("  dropped row: %s\n", e.c_str());
    rows.insert(rows.end(), std::make_move_iterator(r.frames.begin()), std::make_move_iterator(r.frames.end()));
  }
  PreparedGestures p = prepareGestures(groupGestureRecordings(rows), classes, {}, max_messages);
  std::printf("%s pre-processing: %zu recordings -> %zu samples, %zu dropped", role, p.recordings,
              p.data.size(), p.droppedTotal());
  for (const auto& [reason, n] : p.dropped) std::printf(" %s=%zu", reason.c_str(), n);
  std::printf("\n");
  for (const std::string& m : p.messages) std::printf("  dropped: %s\n", m.c_str());
  return p;
}

// What both classifiers give the evaluation.
struct Outcome {
  int label = -1;
  bool rejected = true;
};

template <class Classifier, class Workspace>
void evaluate(const Classifier& model, const GestureDataset& test, ConfusionMatrix* cm,
              std::vector<double>* class_us) {
  Workspace ws;
  std::vector<int> counts(test.class_names.size(), 0);
  for (std::size_t i = 0; i < test.size(); ++i) {
    const auto t0 = std::chrono::steady_clock::now();
    const auto p = model.predict(test.samples[i], &ws);
    const auto t1 = std::chrono::steady_clock::now();
    const int truth = test.labels[i];
    cm->add(truth, p.label, p.rejected);
    (*class_us)[truth] += std::chrono::duration<double, std::micro>(t1 - t0).count();
    ++counts[truth];
  }
  for (std::size_t c = 0; c < counts.size(); ++c)
    if (counts[c] > 0) (*class_us)[c] /= counts[c];
}

std::string describe(const Args& a) {
  char buf[256];
  if (a.classifier == "dtw")
    std::snprintf(buf, sizeof buf, "ND-DTW (radius %.2f, smoothing %d, normalisation %s, templates %s, rejection %s gamma %.2f)",
                  a.dtw.radius, a.dtw.smoothing_factor, seriesNormalisationName(a.dtw.normalisation),
                  dtwTemplateSelectionName(a.dtw.templates), a.dtw.null_rejection ? "on" : "off",
                  a.dtw.rejection_gamma);
  else
    std::snprintf(buf, sizeof buf, "discrete HMM (%d symbols, %d states, %s, delta %d, rejection %s below %.2f)",
                  a.dhmm.symbols, a.dhmm.states, a.dhmm.left_right ? "left-right" : "ergodic", a.dhmm.delta,
                  a.dhmm.null_rejection ? "on" : "off", a.dhmm.rejection_threshold);
  return buf;
}

int run(const Args& a) {
  const PreparedGestures train = load("train", a.train, {}, a.max_messages);
  const PreparedGestures test = load("test", a.test, train.data.class_names, a.max_messages);
  if (test.data.size() == 0) throw std::invalid_argument("the test files yield no usable samples");
  std::printf("classes (%zu):", train.data.class_names.size());
  const auto counts = train.data.classCounts();
  for (std::size_t c = 0; c < counts.size(); ++c)
    std::printf(" %s=%d", train.data.class_names[c].c_str(), counts[c]);
  std::printf(" (training samples)\nmodel: %s\n", describe(a).c_str());

  ConfusionMatrix cm(train.data.class_names);
  std::vector<double> class_us(train.data.class_names.size(), 0.0);
  if (a.classifier == "dtw") {
    DtwClassifier model(a.dtw);
    model.train(train.data);
    if (!a.out.empty()) model.save(a.out);
    std::printf("%d templates\n", model.templateCount());
    evaluate<DtwClassifier, DtwWorkspace>(model, test.data, &cm, &class_us);
  } else {
    DhmmClassifier model(a.dhmm);
    model.train(train.data);
    if (!a.out.empty()) model.save(a.out);
    evaluate<DhmmClassifier, DhmmWorkspace>(model, test.data, &cm, &class_us);
  }
  if (!a.out.empty()) std::printf("model written to %s\n", a.out.c_str());

  // Thesis Table 5.2: gesture, accuracy, time.
  std::printf("\n== accuracy and prediction time per gesture (cf. thesis Table 5.2)\n");
  std::printf("%-8s %8s %12s %10s\n", "gesture", "samples", "accuracy %", "time us");
  double total_us = 0.0;
  for (std::size_t c = 0; c < class_us.size(); ++c) {
    const std::size_t n = cm.rowTotal(static_cast<int>(c));
    const double acc = n ? 100.0 * cm.count(static_cast<int>(c), static_cast<int>(c)) / n : 0.0;
    std::printf("%-8s %8zu %12.1f %10.1f\n", cm.classNames()[c].c_str(), n, acc, class_us[c]);
    total_us += class_us[c] * n;
  }
  const double us_per_sample = total_us / cm.total();
  std::printf("%-8s %8zu %12.1f %10.1f\n", "all", cm.total(), cm.accuracyPercent(), us_per_sample);
  std::printf("\n== confusion matrix (cf. thesis Tables 5.3/5.4; rows original, columns predicted)\n%s",
              cm.formatConfusion().c_str());
  std::printf("\naccuracy_percent: %.2f\n", cm.accuracyPercent());
  std::printf("predict_us_per_sample: %.1f\n", us_per_sample);
  std::printf("rejected: %zu\n", cm.rejected());
  std::printf("n_test: %zu\n", cm.total());
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  Args args;
  try {
    args = parseArgs(argc, argv);
  } catch (const UsageError& e) {
    std::fprintf(stderr, "train_gestures: %s (see the header of tools/train_gestures.cpp)\n", e.what());
    return 1;
  }
  try {
    return run(args);
  } catch (const FrameFileError& e) {
    std::fprintf(stderr, "train_gestures: cannot read frames: %s\n", e.what());
  } catch (const std::exception& e) {
    std::fprintf(stderr, "train_gestures: %s\n", e.what());
  }
  return 2;
}
