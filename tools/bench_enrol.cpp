// bench_enrol: how a new signer's accuracy grows with the seconds per posture they give
// `enrol` (issue 10 item 7), measured on held-out simulated signers.
//
//   rosrun sign_hand bench_enrol [--signers 5] [--first-signer 40] [--seconds 0,2,5,10]
//       [--shares 0.2] [--classifier svm|knn|anbc] [--labels A,B,C,F,I,L,U,X,Y]
//       [--test-seconds 5] [--seed 1] [--base-subjects 10]
//       [--effects E,E,..|all] [--effects-scale K] [--base-effects E,E,..|all]
//
// Data it makes itself (the simulator, HRI, 120 fps): the base model is trained as the
// shipped hri_letters model is (subjects s00-s09, 240 frames at each of the five positions,
// seed 1; rejection calibrated to 2 % FRR on held-out training subjects). Each new signer
// (s40.., never trained on, nor a test or validation signer of the other tools) records every
// posture twice at the five positions: the first recording is the enrolment (its first
// seconds / 5 at each position, so 2 s per posture is 0.4 s at each of five places), the
// second, made separately, is the test: held-out frames of the same signer. 0 s is the base
// model itself. Both go through the training pre-processing (0.08 s blocks); rejected test
// rows count as wrong.
//
// --effects gives the new signers (never the base) the simulator's real-recording effects
// (docs/simulator.md; `simulate static --effects`): a shipped model trained on plain simulated
// signers meeting people who flip, occlude and sign in their own style, which is where a
// minute of enrolment should pay most. --base-effects trains the base model on signers with
// those effects too (at strength 1), to see what training on real-like data buys before any
// enrolment.
//
// Prints one row per (seconds, share): the accuracy averaged over the signers, its standard
// deviation, the worst and best signer, the rejected fraction, the enrolment rows and
// replication, the adapted threshold and the enrolment's wall time.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <map>
#include <string>
#include <tuple>
#include <vector>

#include "sign_hand/classifiers/classifier_registry.h"
#include "sign_hand/data/posture_dataset.h"
#include "sign_hand/eval/enrolment.h"
#include "sign_hand/eval/eval_data.h"
#include "sign_hand/eval/frr_calibration.h"
#include "sign_hand/sim/hand_model.h"
#include "sign_hand/sim/static_dataset.h"
#include "tool_cli.h"

namespace core = sign_hand::core;
namespace eval = sign_hand::eval;
namespace sim = sign_hand::sim;
namespace tools = sign_hand::tools;

namespace {

constexpr double kFps = 120.0;  // the simulator's frame rate (the Leap's)

struct Args {
  int signers = 5;
  int first_signer = 40;
  std::vector<std::string> seconds_text, shares_text;  // default 0,2,5,10 and 0.2
  std::vector<double> seconds, shares;
  std::string classifier = "svm";
  std::vector<std::string> labels;  // default: the HRI letters
  double test_seconds = 5.0;
  int base_subjects = 10;
  int seed = 1;
  std::vector<std::string> effects;  // the new signers' real-recording effects
  double effects_scale = 1.0;
  std::vector<std::string> base_effects;  // the base model's training signers' effects
};

std::vector<double> numbers(const std::vector<std::string>& text, const char* what, double min) {
  std::vector<double> out;
  for (const std::string& t : text) {
    std::size_t used = 0;
    double v = 0;
    try {
      v = std::stod(t, &used);
    } catch (const std::exception&) {
      used = 0;
    }
    if (used != t.size() || !std::isfinite(v) || v < min)
      throw tools::UsageError(std::string(what) + ": '" + t +
                              "' is not a number >= " + std::to_string(min));
    out.push_back(v);
  }
  return out;
}

double elapsedS(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

// The first `frames` frames of every (subject, label, position, sample) recording.
std::vector<core::LabelledFrame> firstFrames(const std::vector<core::LabelledFrame>& in,
                                             int frames) {
  std::map<std::tuple<std::string, std::string, std::string, int>, int> seen;
  std::vector<core::LabelledFrame> out;
  for (const core::LabelledFrame& f : in)
    if (seen[{f.subject, f.label, f.position, f.sample}]++ < frames) out.push_back(f);
  return out;
}

std::vector<core::LabelledFrame> ofSample(const std::vector<core::LabelledFrame>& in, int sample) {
  std::vector<core::LabelledFrame> out;
  for (const core::LabelledFrame& f : in)
    if (f.sample == sample) out.push_back(f);
  return out;
}

struct Score {
  double accuracy = 0.0, rejected = 0.0, accepted_accuracy = 0.0;
};

Score score(const core::PostureClassifier& m, const core::PostureDataset& test) {
  std::size_t right = 0, rejected = 0;
  for (std::size_t i = 0; i < test.size(); ++i) {
    const core::Prediction p = m.predict(test.row(i));
    if (p.rejected)
      ++rejected;
    else if (p.label == test.labels[i])
      ++right;
  }
  const double n = static_cast<double>(std::max<std::size_t>(1, test.size()));
  const double accepted = static_cast<double>(std::max<std::size_t>(1, test.size() - rejected));
  return {right / n, rejected / n, right / accepted};
}

struct Row {
  double seconds = 0, share = 0;
  std::vector<double> accuracy, rejected, accepted_accuracy, threshold, enrol_s;
  std::vector<std::size_t> rows;
  std::vector<int> replication;
};

double mean(const std::vector<double>& v) {
  double s = 0;
  for (double x : v) s += x;
  return v.empty() ? 0.0 : s / static_cast<double>(v.size());
}

double stddev(const std::vector<double>& v) {
  if (v.size() < 2) return 0.0;
  const double m = mean(v);
  double s = 0;
  for (double x : v) s += (x - m) * (x - m);
  return std::sqrt(s / static_cast<double>(v.size() - 1));
}

int run(const Args& a) {
  const auto t_all = std::chrono::steady_clock::now();
  const sim::HandModel hand = sim::HandModel::load(sim::findUrdf());
  const core::PostureDatasetOptions pre;  // the training defaults (0.08 s blocks)

  // ---- the base model, trained as the shipped hri_letters model is
  sim::StaticDatasetConfig base_cfg;
  base_cfg.mode = sim::Mode::kHri;
  base_cfg.first_subject = 0;
  base_cfg.subjects = a.base_subjects;
  base_cfg.frames_per_position = 240;
  base_cfg.labels = a.labels;
  base_cfg.seed = static_cast<std::uint64_t>(a.seed);
  sim::StaticDatasetConfig base_train_cfg = base_cfg;
  sim::enableRealEffects(base_train_cfg, a.base_effects);
  auto t0 = std::chrono::steady_clock::now();
  const core::PostureDataset base_data =
      core::buildPostureDataset(sim::generateStaticDataset(hand, base_train_cfg), a.labels, pre);
  const std::string base_effects = sim::realEffectsName(base_train_cfg);
  std::printf("base training set: subjects s00-s%02d, effects %s, %zu rows (%.1f s)\n",
              a.base_subjects - 1, base_effects.empty() ? "none" : base_effects.c_str(),
              base_data.size(), elapsedS(t0));
  t0 = std::chrono::steady_clock::now();
  const eval::FrrCalibration cal = eval::calibrateToTargetFrr(
      a.classifier, {}, eval::EvalData::fromPostures(base_data), core::kDefaultTargetFrr);
  std::unique_ptr<core::PostureClassifier> base =
      core::makePostureClassifier(a.classifier, {{"reject", std::to_string(cal.value)}});
  base->setRejectionCalibration(cal.record());
  base->train(base_data);
  std::printf("base model: %s, %s (%.1f s)\n", a.classifier.c_str(), cal.summary().c_str(),
              elapsedS(t0));
  core::PostureDataset base_rows = base_data;
  if (a.classifier != "svm") eval::modelTrainingRows(*base, &base_rows);  // what enrol uses

  // ---- the new signers
  const double max_seconds = *std::max_element(a.seconds.begin(), a.seconds.end());
  const int positions = 5;
  const int enrol_frames = static_cast<int>(std::lround(max_seconds * kFps / positions));
  const int test_frames = static_cast<int>(std::lround(a.test_seconds * kFps / positions));
  std::vector<Row> rows;
  for (double s : a.seconds)
    for (double share : (s == 0 ? std::vector<double>{0.0} : a.shares)) {
      Row r;
      r.seconds = s;
      r.share = share;
      rows.push_back(r);
    }
  for (int k = 0; k < a.signers; ++k) {
    const int index = a.first_signer + k;
    sim::StaticDatasetConfig cfg = base_cfg;
    cfg.first_subject = index;
    cfg.subjects = 1;
    cfg.frames_per_position = std::max(enrol_frames, test_frames);
    cfg.recordings_per_position = 2;
    sim::enableRealEffects(cfg, a.effects);
    sim::scaleRealEffects(cfg, a.effects_scale);
    const std::vector<core::LabelledFrame> frames = sim::generateStaticDataset(hand, cfg);
    const core::PostureDataset test =
        core::buildPostureDataset(firstFrames(ofSample(frames, 1), test_frames), a.labels, pre);
    const std::vector<core::LabelledFrame> enrolment = ofSample(frames, 0);
    const std::string who = sim::subjectId(sim::Mode::kHri, index);
    for (Row& r : rows) {
      if (r.seconds == 0) {
        const Score sc = score(*base, test);
        r.accuracy.push_back(sc.accuracy);
        r.rejected.push_back(sc.rejected);
        r.accepted_accuracy.push_back(sc.accepted_accuracy);
        r.threshold.push_back(base->rejectionThreshold());
        r.rows.push_back(0);
        r.replication.push_back(0);
        r.enrol_s.push_back(0);
        continue;
      }
      const int n = static_cast<int>(std::lround(r.seconds * kFps / positions));
      const core::PostureDataset signer =
          core::buildPostureDataset(firstFrames(enrolment, n), a.labels, pre);
      eval::EnrolmentOptions o;
      o.signer_share = r.share;
      const auto te = std::chrono::steady_clock::now();
      const eval::EnrolmentResult e = eval::enrolSigner(*base, base_rows, signer, who, o);
      r.enrol_s.push_back(elapsedS(te));
      const Score sc = score(*e.model, test);
      r.accuracy.push_back(sc.accuracy);
      r.rejected.push_back(sc.rejected);
      r.accepted_accuracy.push_back(sc.accepted_accuracy);
      r.threshold.push_back(e.threshold);
      r.rows.push_back(signer.size());
      r.replication.push_back(e.replication);
    }
    std::printf("signer %s: %zu test rows; base %.2f %%", who.c_str(), test.size(),
                100.0 * rows.front().accuracy.back());
    for (const Row& r : rows)
      if (r.seconds > 0)
        std::printf(", %g s (share %g) %.2f %%", r.seconds, r.share, 100.0 * r.accuracy.back());
    std::printf("\n");
  }

  std::string effects_text = a.effects.empty() ? "none" : "";
  for (const std::string& e : a.effects) effects_text += (effects_text.empty() ? "" : ",") + e;
  std::printf(
      "\n== accuracy on held-out frames of %d new signers (s%02d..), %s, effects %s (x%g), "
      "rejected counted as wrong\n",
      a.signers, a.first_signer, a.classifier.c_str(), effects_text.c_str(), a.effects_scale);
  std::printf("%-10s %6s %12s %7s %7s %7s %10s %10s %6s %6s %9s %8s\n", "s/posture", "share",
              "accuracy %", "sd", "worst", "best", "rejected %", "accepted %", "rows", "copies",
              "threshold", "enrol s");
  for (const Row& r : rows) {
    std::vector<double> rows_d(r.rows.begin(), r.rows.end());
    std::vector<double> rep_d(r.replication.begin(), r.replication.end());
    std::printf("%-10g %6g %12.2f %7.2f %7.2f %7.2f %10.2f %10.2f %6.0f %6.0f %9.4f %8.2f\n",
                r.seconds, r.share, 100.0 * mean(r.accuracy), 100.0 * stddev(r.accuracy),
                100.0 * *std::min_element(r.accuracy.begin(), r.accuracy.end()),
                100.0 * *std::max_element(r.accuracy.begin(), r.accuracy.end()),
                100.0 * mean(r.rejected), 100.0 * mean(r.accepted_accuracy), mean(rows_d),
                mean(rep_d), mean(r.threshold), mean(r.enrol_s));
  }
  for (const Row& r : rows)
    std::printf("enrol_accuracy_percent %gs share %g: %.2f\n", r.seconds, r.share,
                100.0 * mean(r.accuracy));
  std::printf("total time: %.1f s\n", elapsedS(t_all));
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app(
      "bench_enrol: accuracy of new simulated signers after enrolling 0, 2, 5, 10 s per "
      "posture (issue 10 item 7); makes its own data",
      "bench_enrol");
  tools::configureApp(app);
  Args a;
  app.add_option("--signers", a.signers, "new signers to average over")
      ->check(CLI::Range(1, 100))
      ->capture_default_str();
  app.add_option("--first-signer", a.first_signer, "the first new signer's index (s40)")
      ->check(CLI::Range(10, 10000))
      ->capture_default_str();
  tools::addList(app, "--seconds", &a.seconds_text, "seconds per posture to enrol (0: base)");
  tools::addList(app, "--shares", &a.shares_text,
                 "signer_share values to compare (enrolment.h: copies / base rows)");
  app.add_option("--classifier", a.classifier, "svm, knn or anbc")->capture_default_str();
  tools::addList(app, "--labels", &a.labels, "postures (default: the HRI letters)");
  app.add_option("--test-seconds", a.test_seconds, "held-out seconds per posture to test on")
      ->check(CLI::Range(0.1, 60.0))
      ->capture_default_str();
  app.add_option("--seed", a.seed, "the simulator's seed")->capture_default_str();
  app.add_option("--base-subjects", a.base_subjects,
                 "training subjects of the base model (s00..; the shipped models: 10; the "
                 "issue's real static set had 3 people)")
      ->check(CLI::Range(2, 10))
      ->capture_default_str();
  tools::addList(app, "--effects", &a.effects,
                 "the new signers' real-recording effects (hand_type_flips, short_recordings, "
                 "occlusion_guesses, posture_styles, or all; default none)");
  tools::addList(app, "--base-effects", &a.base_effects,
                 "the base model's training signers' effects (default none: as shipped)");
  app.add_option("--effects-scale", a.effects_scale, "times the effects' assumed strengths")
      ->check(CLI::Range(0.0, 10.0))
      ->capture_default_str();
  return tools::runTool(
      app, argc, argv,
      [&] {
        // Defaults here: a list option appends to what it holds.
        if (a.seconds_text.empty()) a.seconds_text = {"0", "2", "5", "10"};
        if (a.shares_text.empty()) a.shares_text = {"0.2"};
        if (a.labels.empty()) a.labels = {"A", "B", "C", "F", "I", "L", "U", "X", "Y"};
        a.seconds = numbers(a.seconds_text, "--seconds", 0.0);
        a.shares = numbers(a.shares_text, "--shares", 1e-6);
        if (a.seconds.empty() || a.shares.empty())
          throw tools::UsageError("--seconds and --shares need values");
        if (a.classifier != "svm" && a.classifier != "knn" && a.classifier != "anbc")
          throw tools::UsageError("--classifier: svm, knn or anbc");
      },
      [&] { return run(a); });
}
