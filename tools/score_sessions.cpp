// score_sessions: the live static chain (core::StaticPostureRecogniser, exactly what
// classifier_node runs) over many simulated signing sessions, offline and without ROS, scored
// against the simulator's ground truth as the demo scores a bag. For tuning the real-time
// parameters on more signers than a bag holds.
//
//   score_sessions --model config/models/hri_digits.model --mode hri --labels 0,1,...,9
//                  [--subjects 10-19] [--repeats 2] [--seed 100] [--urdf FILE]
//   score_sessions ... --gesture-model config/models/gestures.model [--gestures G,G,..]
//                  [--idle N] [--gamma G] [--confirm S] [--holdoff S]
// With a gesture model the sessions are mixed (postures, the dynamic gestures, N pauses or
// meaningless movements a round) and core::GestureSpotter and core::RecognitionArbiter, as
// classifier_node runs them, spot the gestures on the same stream: spotting precision and
// recall are printed too, and postures published during gestures count as spurious.
// Prints one line per session and the totals, ending with machine-readable lines.
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <sstream>
#include <string>
#include <vector>

#include "sign_hand/classify/posture_classifier.h"
#include "sign_hand/eval/gesture_spotting_score.h"
#include "sign_hand/eval/session_score.h"
#include "sign_hand/pipeline/gesture_spotter.h"
#include "sign_hand/pipeline/recognition_arbiter.h"
#include "sign_hand/pipeline/static_posture_recogniser.h"
#include "sign_hand/sim/hand_model.h"
#include "sign_hand/sim/random.h"
#include "sign_hand/sim/session_simulator.h"
#include "tool_cli.h"

using namespace sign_hand::core;
namespace sim = sign_hand::sim;
using namespace sign_hand::eval;
namespace tools = sign_hand::tools;

namespace {

struct Args {
  std::string model_path, urdf, mode_name = "hri", subjects = "10-19", gesture_model_path;
  std::vector<std::string> labels, gestures;
  int repeats = 2, idle = 2;
  double gamma = -1.0, confirm = -1.0, holdoff = -1.0;
  unsigned long seed = 100;
  int first = 0, last = 0;  // from subjects
};

void addOptions(CLI::App& app, Args& a) {
  app.add_option("--model", a.model_path, "posture model file")->required();
  tools::addList(app, "--labels", &a.labels, "the postures the signers sign")->required();
  app.add_option("--mode", a.mode_name, "hri or rri")->capture_default_str();
  app.add_option("--subjects", a.subjects, "simulated signers A-B")->capture_default_str();
  app.add_option("--repeats", a.repeats, "times each label is signed per session")->capture_default_str();
  app.add_option("--seed", a.seed, "session seed (plus the subject index)")->capture_default_str();
  app.add_option("--urdf", a.urdf, "hand model (default: human_hand.urdf of the package)");
  const std::string g = "Gesture spotting";
  app.add_option("--gesture-model", a.gesture_model_path, "DTW gesture model: mixed sessions")->group(g);
  tools::addList(app, "--gestures", &a.gestures, "gestures performed (default: the model's)")->group(g);
  app.add_option("--idle", a.idle, "pauses or meaningless movements a round")->capture_default_str()->group(g);
  app.add_option("--gamma", a.gamma, "DTW rejection gamma (default: the model's)")->group(g);
  app.add_option("--confirm", a.confirm, "spotter confirmation time, s (default: the spotter's)")->group(g);
  app.add_option("--holdoff", a.holdoff, "arbiter hold-off, s (default: the arbiter's)")->group(g);
}

void check(Args& a) {
  if (std::sscanf(a.subjects.c_str(), "%d-%d", &a.first, &a.last) != 2 || a.last < a.first)
    throw tools::UsageError("--subjects wants A-B");
}

int run(const Args& args);

}  // namespace

int main(int argc, char** argv) {
  CLI::App app("score_sessions: the live static chain over simulated signing sessions, scored "
               "against the simulator's ground truth", "score_sessions");
  tools::configureApp(app);
  Args args;
  addOptions(app, args);
  return tools::runTool(app, argc, argv, [&] { check(args); }, [&] { return run(args); },
                        {/*usage=*/2, /*failure=*/1});
}

namespace {

int run(const Args& args) {
  const std::string& model_path = args.model_path;
  const std::string& urdf = args.urdf;
  const std::string& mode_name = args.mode_name;
  const std::string& gesture_model_path = args.gesture_model_path;
  const std::vector<std::string>& labels = args.labels;
  std::vector<std::string> gestures = args.gestures;
  const int repeats = args.repeats, idle = args.idle, first = args.first, last = args.last;
  const double gamma = args.gamma, confirm = args.confirm, holdoff = args.holdoff;
  const unsigned long seed = args.seed;
  try {
    const sim::HandModel hand = sim::HandModel::load(urdf.empty() ? sim::findUrdf() : urdf);
    const sim::Mode mode = sim::parseMode(mode_name);
    std::shared_ptr<const DtwClassifier> gesture_model;
    GestureSpotterOptions spot_options;
    if (confirm >= 0.0) spot_options.confirm_after_s = confirm;
    if (!gesture_model_path.empty()) {
      auto m = std::make_shared<DtwClassifier>(DtwClassifier::load(gesture_model_path));
      if (gamma >= 0.0) m->setRejectionGamma(gamma);
      if (gestures.empty()) gestures = m->classNames();
      gesture_model = m;
    }
    SessionScore total;
    SpottingScore spot_total;
    double spot_seconds = 0.0, spot_max_us = 0.0;
    std::uint64_t spot_frames = 0;
    int static_in_gestures = 0, superseded = 0;
    int sessions = 0;
    for (int subject = first; subject <= last; ++subject) {
      sim::SessionConfig config;
      config.mode = mode;
      config.seed = seed + static_cast<unsigned long>(subject);
      config.subject_index = subject;
      // Every label `repeats` times, shuffled, never the same twice in a row.
      sim::Rng rng(config.seed);
      std::vector<std::string> items = labels;
      if (gesture_model) {
        config.gestures = gestures;
        items.insert(items.end(), gestures.begin(), gestures.end());
        for (int k = 0; k < idle; ++k) items.push_back(sim::kIdleToken);
      }
      for (int r = 0; r < repeats; ++r) {
        std::vector<std::string> round = items;
        for (std::size_t k = round.size(); k > 1; --k) std::swap(round[k - 1], round[rng.uniformInt(0, static_cast<int>(k) - 1)]);
        if (!config.sequence.empty() && config.sequence.back() == round.front()) std::swap(round.front(), round.back());
        config.sequence.insert(config.sequence.end(), round.begin(), round.end());
      }
      sim::SessionSimulator simulator(hand, config);
      StaticPostureRecogniser recogniser(loadPostureClassifier(model_path), StaticRecogniserOptions{});
      std::unique_ptr<GestureSpotter> spotter;
      if (gesture_model) spotter = std::make_unique<GestureSpotter>(gesture_model, spot_options);
      ArbiterOptions arbiter_options;
      if (holdoff >= 0.0) arbiter_options.static_holdoff_s = holdoff;
      RecognitionArbiter arbiter(arbiter_options);
      std::vector<TruthSpan> truth;
      std::vector<RecognitionEvent> events;
      std::vector<FrameSpan> gesture_truth, gesture_reports;
      auto report = [&](const SpottedGesture& g) {
        gesture_reports.push_back({g.first_frame_id, g.last_frame_id, g.label});
      };
      while (!simulator.finished()) {
        const HandFrame f = simulator.next();
        if (simulator.spanStarted()) {
          const auto& s = simulator.span();
          truth.push_back({s.first_frame_id, s.last_frame_id,
                           s.kind == sim::GroundTruthSpan::Kind::kStatic ? s.label : std::string()});
          if (s.kind == sim::GroundTruthSpan::Kind::kDynamic)
            gesture_truth.push_back({s.first_frame_id, s.last_frame_id, s.label});
        }
        std::optional<RecognisedPosture> posture = recogniser.process(f);
        if (!spotter) {
          if (posture) events.push_back({posture->frame_id, posture->label, posture->rejected});
        } else {
          if (posture) arbiter.addPosture(*posture);
          const auto t0 = std::chrono::steady_clock::now();
          std::optional<SpottedGesture> g = spotter->process(f);
          const double us = std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - t0).count();
          spot_seconds += us * 1e-6;
          spot_max_us = std::max(spot_max_us, us);
          ++spot_frames;
          if (g) {
            for (const auto& p : arbiter.addGesture(*g)) events.push_back({p.frame_id, p.label, p.rejected});
            report(*g);
          }
          for (const auto& p : arbiter.release(f.stamp, spotter->pending(), spotter->matchingFrom()))
            events.push_back({p.frame_id, p.label, p.rejected});
        }
      }
      if (spotter) {
        if (auto g = spotter->flush()) {
          for (const auto& p : arbiter.addGesture(*g)) events.push_back({p.frame_id, p.label, p.rejected});
          report(*g);
        }
        for (const auto& p : arbiter.flush()) events.push_back({p.frame_id, p.label, p.rejected});
        superseded += static_cast<int>(arbiter.counters().postures_superseded);
      }
      const SessionScore s = scoreSession(truth, events);
      std::printf("subject %-8s postures %3d correct %3d wrong %2d rejected %2d missed %2d spurious %2d duplicates %2d  %.1f %%\n",
                  simulator.subject().id.c_str(), s.spans, s.correct, s.wrong, s.rejected, s.missed, s.spurious,
                  s.duplicates, s.accuracyPercent());
      if (spotter) {
        // Where the spurious postures came from: inside a gesture, or elsewhere (idle, moves).
        int in_gesture = 0;
        for (const auto& e : events)
          for (const auto& t : gesture_truth)
            if (!e.rejected && e.source_frame_id >= t.first_frame_id && e.source_frame_id <= t.last_frame_id) ++in_gesture;
        static_in_gestures += in_gesture;
        const SpottingScore g = scoreSpotting(gesture_truth, gesture_reports);
        std::printf("         %-8s gestures %3d correct %3d wrong %2d missed %2d false alarms %2d duplicates %2d  "
                    "precision %.1f %% recall %.1f %%\n",
                    "", g.spans, g.correct, g.wrong, g.missed, g.false_alarms, g.duplicates, g.precisionPercent(),
                    g.recallPercent());
        if (g.correct != g.spans || g.reports != g.spans) {
          std::string e, r;
          for (const auto& l : g.expected) e += " " + l;
          for (const auto& l : g.recognised) r += " " + l;
          std::printf("           expected:%s\n           reported:%s\n", e.c_str(), r.c_str());
          const GestureSpotterCounters& c = spotter->counters();
          std::printf("           spotter: frames %lu moving %lu windows %lu still %lu dropped %lu classified %lu "
                      "rejected %lu candidates %lu\n",
                      (unsigned long)c.frames, (unsigned long)c.moving, (unsigned long)c.windows,
                      (unsigned long)c.windows_still, (unsigned long)c.windows_dropped,
                      (unsigned long)c.windows_classified, (unsigned long)c.windows_rejected,
                      (unsigned long)c.candidates);
        }
        spot_total.add(g);
      }
      total.spans += s.spans;
      total.correct += s.correct;
      total.wrong += s.wrong;
      total.rejected += s.rejected;
      total.missed += s.missed;
      total.spurious += s.spurious;
      total.duplicates += s.duplicates;
      ++sessions;
    }
    std::printf("sessions: %d\npostures: %d\ncorrect: %d\nwrong: %d\nrejected: %d\nmissed: %d\nspurious: %d\nduplicates: %d\n"
                "accuracy_percent: %.2f\n",
                sessions, total.spans, total.correct, total.wrong, total.rejected, total.missed, total.spurious,
                total.duplicates, total.accuracyPercent());
    if (gesture_model) {
      std::printf("postures_reported_during_gestures: %d\npostures_superseded_by_gestures: %d\n", static_in_gestures,
                  superseded);
      std::printf("gestures: %d\ngestures_correct: %d\ngestures_wrong: %d\ngestures_missed: %d\n"
                  "gesture_false_alarms: %d\ngesture_duplicates: %d\nspotting_precision_percent: %.2f\n"
                  "spotting_recall_percent: %.2f\nspotter_us_per_frame_mean: %.2f\nspotter_us_per_frame_max: %.1f\n",
                  spot_total.spans, spot_total.correct, spot_total.wrong, spot_total.missed, spot_total.false_alarms,
                  spot_total.duplicates, spot_total.precisionPercent(), spot_total.recallPercent(),
                  spot_frames ? spot_seconds * 1e6 / spot_frames : 0.0, spot_max_us);
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "score_sessions: %s\n", e.what());
    return 1;
  }
  return 0;
}

}  // namespace
