// score_sessions: the live static chain (core::StaticPostureRecogniser, exactly what
// classifier_node runs) over many simulated signing sessions, offline and without ROS, scored
// against the simulator's ground truth as the demo scores a bag. For tuning the real-time
// parameters on more signers than a bag holds.
//
//   score_sessions --model config/models/hri_digits.model --mode hri --labels 0,1,...,9
//                  [--subjects 10-19] [--repeats 2] [--seed 100] [--urdf FILE]
// Prints one line per session and the totals, ending with machine-readable lines.
#include <cstdio>
#include <cstdlib>
#include <sstream>
#include <string>
#include <vector>

#include "sign_hand/classify/posture_classifier.h"
#include "sign_hand/eval/session_score.h"
#include "sign_hand/pipeline/static_posture_recogniser.h"
#include "sign_hand/sim/hand_model.h"
#include "sign_hand/sim/random.h"
#include "sign_hand/sim/session_simulator.h"

using namespace sign_hand::core;

namespace {

std::vector<std::string> split(const std::string& s) {
  std::vector<std::string> out;
  std::stringstream in(s);
  for (std::string item; std::getline(in, item, ',');)
    if (!item.empty()) out.push_back(item);
  return out;
}

const char* const kUsage =
    "usage: score_sessions --model FILE --labels L,L,.. [--mode hri|rri] [--subjects A-B] "
    "[--repeats N] [--seed S] [--urdf FILE]\n";

int usage(const std::string& why) {
  std::fprintf(stderr, "score_sessions: %s\n%s", why.c_str(), kUsage);
  return 2;
}

}  // namespace

int main(int argc, char** argv) {
  std::string model_path, urdf, mode_name = "hri", subjects = "10-19";
  std::vector<std::string> labels;
  int repeats = 2;
  unsigned long seed = 100;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    auto value = [&]() -> std::string {
      if (i + 1 >= argc) {
        std::fprintf(stderr, "score_sessions: %s needs a value\n", a.c_str());
        std::exit(2);
      }
      return argv[++i];
    };
    if (a == "--model") model_path = value();
    else if (a == "--labels") labels = split(value());
    else if (a == "--mode") mode_name = value();
    else if (a == "--subjects") subjects = value();
    else if (a == "--repeats") repeats = std::atoi(value().c_str());
    else if (a == "--seed") seed = std::strtoul(value().c_str(), nullptr, 10);
    else if (a == "--urdf") urdf = value();
    else if (a == "--help" || a == "-h") {
      std::fputs(kUsage, stdout);
      return 0;
    } else return usage("unknown argument " + a);
  }
  if (model_path.empty() || labels.empty()) return usage("--model and --labels are required");
  int first = 0, last = 0;
  if (std::sscanf(subjects.c_str(), "%d-%d", &first, &last) != 2 || last < first) return usage("--subjects wants A-B");

  try {
    const sim::HandModel hand = sim::HandModel::load(urdf.empty() ? sim::findUrdf() : urdf);
    const sim::Mode mode = sim::parseMode(mode_name);
    SessionScore total;
    int sessions = 0;
    for (int subject = first; subject <= last; ++subject) {
      sim::SessionConfig config;
      config.mode = mode;
      config.seed = seed + static_cast<unsigned long>(subject);
      config.subject_index = subject;
      // Every label `repeats` times, shuffled, never the same twice in a row.
      sim::Rng rng(config.seed);
      for (int r = 0; r < repeats; ++r) {
        std::vector<std::string> round = labels;
        for (std::size_t k = round.size(); k > 1; --k) std::swap(round[k - 1], round[rng.uniformInt(0, static_cast<int>(k) - 1)]);
        if (!config.sequence.empty() && config.sequence.back() == round.front()) std::swap(round.front(), round.back());
        config.sequence.insert(config.sequence.end(), round.begin(), round.end());
      }
      sim::SessionSimulator simulator(hand, config);
      StaticPostureRecogniser recogniser(loadPostureClassifier(model_path), StaticRecogniserOptions{});
      std::vector<TruthSpan> truth;
      std::vector<RecognitionEvent> events;
      while (!simulator.finished()) {
        const HandFrame f = simulator.next();
        if (simulator.spanStarted()) {
          const auto& s = simulator.span();
          truth.push_back({s.first_frame_id, s.last_frame_id,
                           s.kind == sim::GroundTruthSpan::Kind::kStatic ? s.label : std::string()});
        }
        if (auto p = recogniser.process(f)) events.push_back({p->frame_id, p->label, p->rejected});
      }
      const SessionScore s = scoreSession(truth, events);
      std::printf("subject %-8s postures %3d correct %3d wrong %2d rejected %2d missed %2d spurious %2d duplicates %2d  %.1f %%\n",
                  simulator.subject().id.c_str(), s.spans, s.correct, s.wrong, s.rejected, s.missed, s.spurious,
                  s.duplicates, s.accuracyPercent());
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
  } catch (const std::exception& e) {
    std::fprintf(stderr, "score_sessions: %s\n", e.what());
    return 1;
  }
  return 0;
}
