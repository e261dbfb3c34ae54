// train_gestures: the dynamic-gesture training and evaluation of thesis 5.2-5.6, from gesture
// frame files (simulate gestures) to a model file and the tables of thesis 5.6.
//
//   rosrun sign_hand train_gestures --train train.csv[,more.csv] --test test.csv [--out FILE]
//       [--classifier dtw|hmm] [--normalise auto|none|offset|znorm|centre_extent]
//       [--resample -1|0|N] [--templates auto|medoid|all] [--radius 0.25] [--smoothing 5]
//       [--gamma 0.25]                                                      (DTW)
//       [--symbols 20] [--states 10] [--threshold 0.2] [--seed 1]          (DHMM)
//       [--no-rejection] [--max-messages 10]
//       [--spotting-sessions N [--subject-seed 1] [--session-postures 0,..,9] [--session-idle 2]]
//
// Defaults are the thesis' parameters (5.6; dtw_classifier.h, dhmm_classifier.h), except the
// DTW's normalisation and resampling: unless given, they are chosen by cross-validation on
// the training set (subject-wise; dtw_model_selection.h), printed with every candidate's
// score, and stored in the model. Prints what
// the pre-processing dropped and why, per-class accuracy and prediction time as thesis Table
// 5.2, the confusion matrix as Tables 5.3/5.4 (rows original, columns predicted), and ends
// with machine-readable lines:
//   accuracy_percent: X        (rejected test samples count as wrong)
//   predict_us_per_sample: Y
//   rejected: N
//   n_test: M
// With --spotting-sessions N (DTW only) the rejection is calibrated where the model is used:
// every training subject (the simulator's signer of the recordings, --subject-seed) signs one
// mixed session with every gesture and posture N times, the live spotter runs over it with a
// model trained without that subject (leave-subjects-out folds) and classifier_node's default
// spotter parameters, and every class gets its own gamma (eval/spotting_calibration.h); --gamma
// and the clip-based calibration are then not used.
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
#include "sign_hand/data/frame_file.h"
#include "sign_hand/data/gesture_samples.h"
#include "sign_hand/dynamic/dhmm_classifier.h"
#include "sign_hand/dynamic/dtw_classifier.h"
#include "sign_hand/eval/eval_data.h"
#include "sign_hand/eval/evaluation.h"
#include "sign_hand/eval/frr_calibration.h"
#include "sign_hand/eval/spotting_calibration.h"
#include "sign_hand/ros/classifier_params.h"
#include "sign_hand/sim/hand_model.h"
#include "sign_hand/sim/random.h"
#include "sign_hand/sim/session_simulator.h"
#include "sign_hand/sim/subject.h"
#include "tool_cli.h"

using namespace sign_hand::core;
using namespace sign_hand::eval;
namespace tools = sign_hand::tools;
namespace sim = sign_hand::sim;

namespace {

struct Args {
  tools::DataFiles files;
  std::string out;
  std::string classifier = "dtw";
  DtwOptions dtw;
  std::string normalise = "auto";
  int resample = -1;
  std::string templates = "auto";
  DhmmOptions dhmm;
  bool no_rejection = false;
  tools::RejectionOptions rejection;
  bool knob_given = false;  // --gamma (dtw) / --threshold (hmm) on the command line
  // The spotting calibration (0 rounds: off).
  int spotting_rounds = 0;
  std::uint64_t subject_seed = 1;
  std::vector<std::string> session_postures = {"0", "1", "2", "3", "4", "5", "6", "7", "8", "9"};
  int session_idle = 2;
};

void addOptions(CLI::App& app, Args& a) {
  tools::addDataFiles(app, &a.files, /*test_required=*/true);
  app.add_option("--out", a.out, "model file to write (default: none)");
  // The registry's gesture classifiers, by CLI name or alias ("dhmm" is the HMM's old name).
  app.add_option("--classifier", a.classifier,
                 joinClassifierNames(classifierNames(ClassifierKind::kGesture)))
      ->transform(CLI::Validator(
          [](std::string& name) {
            const std::vector<std::string> gestures = classifierNames(ClassifierKind::kGesture);
            try {
              name = findClassifier(name).name;
            } catch (const std::invalid_argument&) {
              return "expected " + joinClassifierNames(gestures);
            }
            if (std::find(gestures.begin(), gestures.end(), name) == gestures.end())
              return "expected " + joinClassifierNames(gestures);
            return std::string();
          },
          "NAME"))
      ->capture_default_str();
  const std::string dtw = "ND-DTW (dtw_classifier.h)", dhmm = "Discrete HMM (dhmm_classifier.h)";
  app.add_option("--normalise", a.normalise,
                 "series normalisation: none, offset, znorm, centre_extent, or auto (chosen by "
                 "cross-validation on the training set)")
      ->check(CLI::IsMember({"auto", "none", "offset", "znorm", "centre_extent"}, CLI::ignore_case))
      ->capture_default_str()
      ->group(dtw);
  app.add_option("--resample", a.resample,
                 "resample every sample to N frames first; 0: off; -1: chosen by "
                 "cross-validation (0 or 30 x --smoothing)")
      ->check(CLI::Range(-1, 100000))
      ->capture_default_str()
      ->group(dtw);
  app.add_option("--templates", a.templates,
                 "templates per class: medoid, all, or auto (chosen by cross-validation on the "
                 "training set)")
      ->check(CLI::IsMember({"auto", "medoid", "all"}, CLI::ignore_case))
      ->capture_default_str()
      ->group(dtw);
  app.add_option("--radius", a.dtw.radius, "warping band radius, fraction of the length")
      ->capture_default_str()
      ->group(dtw);
  app.add_option("--smoothing", a.dtw.smoothing_factor, "moving-average factor")
      ->capture_default_str()
      ->group(dtw);
  app.add_option("--gamma", a.dtw.rejection_gamma, "null rejection: mean + gamma * sd")
      ->capture_default_str()
      ->group(dtw);
  app.add_option("--symbols", a.dhmm.symbols, "k-means symbols")
      ->capture_default_str()
      ->group(dhmm);
  app.add_option("--states", a.dhmm.states, "hidden states")->capture_default_str()->group(dhmm);
  app.add_option("--threshold,--dhmm-threshold", a.dhmm.rejection_threshold, "rejection threshold")
      ->capture_default_str()
      ->group(dhmm);
  app.add_option("--seed", a.dhmm.seed, "k-means and training seed")
      ->capture_default_str()
      ->group(dhmm);
  app.add_flag("--no-rejection", a.no_rejection, "no null rejection (either classifier)");
  tools::addRejectionOptions(app, &a.rejection);
  const std::string spot = "Spotting calibration (DTW; eval/spotting_calibration.h)";
  app.add_option("--spotting-sessions", a.spotting_rounds,
                 "rounds of every gesture and posture in each training subject's mixed session; "
                 "0: off (clip-based calibration or --gamma)")
      ->check(CLI::Range(0, 100))
      ->capture_default_str()
      ->group(spot);
  app.add_option("--subject-seed", a.subject_seed,
                 "simulator seed of the training recordings (their signers sign the sessions)")
      ->capture_default_str()
      ->group(spot);
  tools::addList(app, "--session-postures", &a.session_postures,
                 "HRI postures signed between the gestures")
      ->group(spot);
  app.add_option("--session-idle", a.session_idle, "pauses or meaningless movements a round")
      ->check(CLI::Range(0, 100))
      ->capture_default_str()
      ->group(spot);
}

// The training subject `who` ("s03": the simulator's signer 3 of the recordings' seed) signs
// every gesture and posture `rounds` times, shuffled (never the same twice in a row), with
// pauses and meaningless movements, as score_sessions' mixed sessions.
std::vector<SpottingSession> trainingSubjectSession(const Args& a, const sim::HandModel& hand,
                                                    const std::vector<std::string>& gestures,
                                                    const std::string& who) {
  int index = -1;
  char rest = 0;
  if (std::sscanf(who.c_str(), "s%d%c", &index, &rest) != 1 || index < 0)
    throw std::invalid_argument("spotting calibration: subject '" + who +
                                "' is not a simulated signer (sNN)");
  sim::SessionConfig config;
  config.mode = sim::Mode::kHri;
  config.seed = a.subject_seed;
  config.subject_index = index;
  config.subject = sim::makeHumanSubject(index, a.subject_seed, hand.handLength());
  config.gestures = gestures;
  std::vector<std::string> items = a.session_postures;
  items.insert(items.end(), gestures.begin(), gestures.end());
  for (int k = 0; k < a.session_idle; ++k) items.push_back(sim::kIdleToken);
  sim::Rng rng = sim::Rng::derive(a.subject_seed, "spotting_session:" + who);
  sim::appendShuffledRounds(items, a.spotting_rounds, rng, &config.sequence);
  sim::SessionSimulator simulator(hand, config);
  SpottingSession s;
  s.subject = who;
  while (!simulator.finished()) {
    s.frames.push_back(simulator.next());
    if (simulator.spanStarted() && simulator.span().kind == sim::GroundTruthSpan::Kind::kDynamic)
      s.gestures.push_back({simulator.span().first_frame_id, simulator.span().last_frame_id,
                            simulator.span().label});
  }
  return {s};
}

// Every class's gamma from the training subjects' sessions (see the top of this file).
void calibrateOnSessions(const Args& a, const PreparedGestures& train, DtwClassifier* model) {
  const sim::HandModel hand = sim::HandModel::load(sim::findUrdf());
  sign_hand::ClassifierNodeConfig node;  // classifier_node's defaults (config/classifier.yaml)
  node.deriveShared();
  const SpottingGammaCalibration c = calibrateSpottingGamma(
      model->options(), train.data, train.subjects, node.spotter, [&](const std::string& who) {
        return trainingSubjectSession(a, hand, model->classNames(), who);
      });
  model->setClassRejectionGammas(c.gamma);
  model->setRejectionCalibration(c.record());
  std::printf("%s\n", c.summary().c_str());
}

// The model's parameters as the registry's keys, for the calibration's fold models.
ClassifierParams registryParams(const Args& a) {
  ClassifierParams p = a.rejection.params();
  if (a.classifier == "dtw") {
    p.set("radius", a.dtw.radius);
    p.set("smoothing", std::to_string(a.dtw.smoothing_factor));
    // The fold models are the model being trained: what is left open stays open (each fold
    // chooses on its own training part).
    p.set("normalise", a.dtw.choose_normalisation ? std::string("auto")
                                                  : seriesNormalisationName(a.dtw.normalisation));
    p.set("resample", std::to_string(a.dtw.choose_resampling ? -1 : a.dtw.resample_length));
    p.set("templates", a.dtw.choose_templates                                 ? "auto"
                       : a.dtw.templates == DtwTemplateSelection::kAllSamples ? "all"
                                                                              : "medoid");
    p.set("null_rejection", a.dtw.null_rejection ? "1" : "0");
    if (a.knob_given) p.set("gamma", a.dtw.rejection_gamma);
  } else {
    p.set("states", std::to_string(a.dhmm.states));
    p.set("symbols", std::to_string(a.dhmm.symbols));
    p.set("delta", std::to_string(a.dhmm.delta));
    p.set("downsample", std::to_string(a.dhmm.downsample_factor));
    p.set("restarts", std::to_string(a.dhmm.random_restarts));
    p.set("seed", std::to_string(a.dhmm.seed));
    p.set("null_rejection", a.dhmm.null_rejection ? "1" : "0");
    if (a.knob_given) p.set("threshold", a.dhmm.rejection_threshold);
  }
  return p;
}

// Self-calibrating rejection (issue 10; eval/frr_calibration.h): the knob from held-out
// training subjects, unless given, switched off or --rejection thesis. Returns how the knob
// was chosen, for the model file's [rejection] (method fixed when it was not calibrated).
RejectionCalibration calibrate(Args& a, const PreparedGestures& train) {
  if (a.no_rejection || a.spotting_rounds > 0) return {};
  const ClassifierParams p = registryParams(a);
  const RejectionPolicy policy = rejectionPolicy(a.classifier, p);
  if (!policy.calibrated) return {};
  const FrrCalibration c = calibrateToTargetFrr(
      a.classifier, p, EvalData::fromGestures(train.data, train.subjects), policy.target_frr);
  std::printf("%s\n", c.summary().c_str());
  if (a.classifier == "dtw")
    a.dtw.rejection_gamma = c.value;
  else
    a.dhmm.rejection_threshold = c.value;
  return c.record();
}

PreparedGestures load(const char* role, const std::vector<std::string>& paths,
                      const std::vector<std::string>& classes, std::size_t max_messages) {
  std::vector<LabelledFrame> rows;
  for (const std::string& path : paths) {
    FrameFileReadResult r = readFrameFile(path);
    std::printf("%s file %s: %zu rows, %zu rows dropped\n", role, path.c_str(), r.rows_read,
                r.rows_dropped);
    for (const std::string& e : r.errors) std::printf("  dropped row: %s\n", e.c_str());
    rows.insert(rows.end(), std::make_move_iterator(r.frames.begin()),
                std::make_move_iterator(r.frames.end()));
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
  if (a.classifier == "dtw" && a.spotting_rounds > 0 && a.dtw.null_rejection)
    std::snprintf(
        buf, sizeof buf,
        "ND-DTW (radius %.2f, smoothing %d, normalisation %s, resample %s, templates "
        "%s, rejection on, gamma per class from spotted sessions)",
        a.dtw.radius, a.dtw.smoothing_factor,
        a.dtw.choose_normalisation ? "auto" : seriesNormalisationName(a.dtw.normalisation),
        a.dtw.choose_resampling ? "auto" : std::to_string(a.dtw.resample_length).c_str(),
        dtwTemplateSelectionName(a.dtw.templates));
  else if (a.classifier == "dtw")
    std::snprintf(
        buf, sizeof buf,
        "ND-DTW (radius %.2f, smoothing %d, normalisation %s, resample %s, templates "
        "%s, rejection %s gamma %.2f)",
        a.dtw.radius, a.dtw.smoothing_factor,
        a.dtw.choose_normalisation ? "auto" : seriesNormalisationName(a.dtw.normalisation),
        a.dtw.choose_resampling ? "auto" : std::to_string(a.dtw.resample_length).c_str(),
        a.dtw.choose_templates ? "auto" : dtwTemplateSelectionName(a.dtw.templates),
        a.dtw.null_rejection ? "on" : "off", a.dtw.rejection_gamma);
  else
    std::snprintf(buf, sizeof buf,
                  "discrete HMM (%d symbols, %d states, %s, delta %d, rejection %s below %.2f)",
                  a.dhmm.symbols, a.dhmm.states, a.dhmm.left_right ? "left-right" : "ergodic",
                  a.dhmm.delta, a.dhmm.null_rejection ? "on" : "off", a.dhmm.rejection_threshold);
  return buf;
}

int run(Args& a) {
  const PreparedGestures train = load("train", a.files.train, {}, a.files.max_messages);
  const PreparedGestures test =
      load("test", a.files.test, train.data.class_names, a.files.max_messages);
  if (test.data.size() == 0) throw std::invalid_argument("the test files yield no usable samples");
  std::printf("classes (%zu):", train.data.class_names.size());
  const auto counts = train.data.classCounts();
  for (std::size_t c = 0; c < counts.size(); ++c)
    std::printf(" %s=%d", train.data.class_names[c].c_str(), counts[c]);
  std::printf(" (training samples)\n");
  const RejectionCalibration calibration = calibrate(a, train);
  std::printf("model: %s\n", describe(a).c_str());

  ConfusionMatrix cm(train.data.class_names);
  std::vector<double> class_us(train.data.class_names.size(), 0.0);
  if (a.classifier == "dtw") {
    DtwClassifier model(a.dtw);
    model.setRejectionCalibration(calibration);
    model.train(train.data, train.subjects);
    if (!model.selection().empty()) {
      const DtwSelection& sel = model.selection();
      std::printf(
          "pre-processing chosen by cross-validation (%s, %d samples, no rejection; the first "
          "within %.3f of the best):\n",
          sel.folds.c_str(), sel.samples, sel.margin);
      for (std::size_t i = 0; i < sel.scores.size(); ++i)
        std::printf("  templates=%-12s normalise=%-18s resample=%-4d cv_accuracy %.3f%s\n",
                    dtwTemplateSelectionName(sel.scores[i].templates),
                    seriesNormalisationName(sel.scores[i].normalisation),
                    sel.scores[i].resample_length, sel.scores[i].accuracy,
                    static_cast<int>(i) == sel.chosen ? "  <- chosen" : "");
    } else if (a.dtw.choose_normalisation || a.dtw.choose_resampling || a.dtw.choose_templates) {
      std::printf("pre-processing: too few samples per class to cross-validate; options kept\n");
    }
    std::printf("dtw_normalisation: %s\ndtw_resample: %d\ndtw_templates: %s\n",
                seriesNormalisationName(model.options().normalisation),
                model.options().resample_length,
                dtwTemplateSelectionName(model.options().templates));
    if (a.spotting_rounds > 0 && !a.no_rejection) calibrateOnSessions(a, train, &model);
    if (!a.out.empty()) model.save(a.out);
    std::printf("%d templates\n", model.templateCount());
    evaluate<DtwClassifier, DtwWorkspace>(model, test.data, &cm, &class_us);
  } else {
    DhmmClassifier model(a.dhmm);
    model.setRejectionCalibration(calibration);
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
  std::printf(
      "\n== confusion matrix (cf. thesis Tables 5.3/5.4; rows original, columns predicted)\n%s",
      cm.formatConfusion().c_str());
  std::printf("\naccuracy_percent: %.2f\n", cm.accuracyPercent());
  std::printf("predict_us_per_sample: %.1f\n", us_per_sample);
  std::printf("rejected: %zu\n", cm.rejected());
  std::printf("n_test: %zu\n", cm.total());
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app(
      "train_gestures: dynamic-gesture training and evaluation (thesis 5.2-5.6) from "
      "gesture frame files",
      "train_gestures");
  tools::configureApp(app);
  Args args;
  addOptions(app, args);
  auto check = [&] {
    if (args.no_rejection) args.dtw.null_rejection = args.dhmm.null_rejection = false;
    args.knob_given = app.count(args.classifier == "dtw" ? "--gamma" : "--threshold") > 0;
    if (args.spotting_rounds > 0 && args.classifier != "dtw")
      throw CLI::ValidationError("--spotting-sessions", "calibrates the DTW only");
    if (args.spotting_rounds > 0 && args.knob_given)
      throw CLI::ValidationError("--spotting-sessions",
                                 "calibrates every class's gamma: do not give --gamma too");
    // Explicit options win; what is left open is chosen by cross-validation at training.
    std::string& n = args.normalise;
    std::transform(n.begin(), n.end(), n.begin(), ::tolower);
    args.dtw.choose_normalisation = n == "auto";
    if (n != "auto")
      args.dtw.normalisation = parseSeriesNormalisation(n == "offset"  ? "offset_first_frame"
                                                        : n == "znorm" ? "z_normalise"
                                                                       : n);
    if (args.resample == 1) throw CLI::ValidationError("--resample", "must be 0, -1 or >= 2");
    args.dtw.choose_resampling = args.resample < 0;
    args.dtw.resample_length = std::max(0, args.resample);
    std::string& t = args.templates;
    std::transform(t.begin(), t.end(), t.begin(), ::tolower);
    args.dtw.choose_templates = t == "auto";
    args.dtw.templates =
        t == "all" ? DtwTemplateSelection::kAllSamples : DtwTemplateSelection::kClassMedoid;
  };
  return tools::runTool(app, argc, argv, check, [&] { return run(args); });
}
