// Benchmark of continuous gesture spotting (core::GestureSpotter, what classifier_node runs on
// /hand_data_dynamic): the work each frame costs, against the frame period (1/120 s).
//
// A simulated mixed session (postures, the ten gestures, pauses and meaningless movement, by an
// unseen signer) is generated first, then fed to the spotter frame by frame; each process()
// call is timed with the thread's CPU clock (what the spotter itself costs, unaffected by other
// processes on a shared machine) and with the wall clock. Prints mean, median, p99, p99.9 and
// max microseconds per frame, the same for evaluation frames only, and how many frames took
// longer than one frame period.
//
// Usage: bench_spotter --model config/models/gestures.model [--subject N] [--seed S]
//                      [--repeats N] [--evaluate-period S] [--urdf FILE]
#include <time.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <string>
#include <vector>

#include "sign_hand/dynamic/dtw_classifier.h"
#include "sign_hand/pipeline/gesture_spotter.h"
#include "sign_hand/sim/gesture_library.h"
#include "sign_hand/sim/hand_model.h"
#include "sign_hand/sim/session_simulator.h"
#include "tool_cli.h"

namespace core = sign_hand::core;
namespace sim = sign_hand::sim;
namespace tools = sign_hand::tools;

namespace {

double threadCpuUs() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return ts.tv_sec * 1e6 + ts.tv_nsec * 1e-3;
}

struct Stats {
  double mean = 0, median = 0, p99 = 0, p999 = 0, max = 0;
  std::size_t n = 0;
};

Stats stats(std::vector<double> v) {
  Stats s;
  s.n = v.size();
  if (v.empty()) return s;
  std::sort(v.begin(), v.end());
  double sum = 0;
  for (double x : v) sum += x;
  s.mean = sum / v.size();
  auto q = [&](double f) {
    return v[std::min(v.size() - 1, static_cast<std::size_t>(f * (v.size() - 1) + 0.5))];
  };
  s.median = q(0.5);
  s.p99 = q(0.99);
  s.p999 = q(0.999);
  s.max = v.back();
  return s;
}

void print(const char* what, const Stats& s) {
  std::printf("%-28s n %7zu  mean %8.2f  median %8.2f  p99 %8.2f  p99.9 %8.2f  max %9.2f us\n",
              what, s.n, s.mean, s.median, s.p99, s.p999, s.max);
}

}  // namespace

int main(int argc, char** argv) {
  std::string model_path, urdf;
  int subject = 13, repeats = 1;
  unsigned long seed = 500;
  double evaluate_period = -1.0;
  CLI::App app("bench_spotter: the gesture spotter's time per frame on a simulated mixed session",
               "bench_spotter");
  tools::configureApp(app);
  app.add_option("--model", model_path, "DTW gesture model")->required();
  app.add_option("--subject", subject, "simulated signer")->capture_default_str();
  app.add_option("--seed", seed, "session seed")->capture_default_str();
  app.add_option("--repeats", repeats, "rounds of the gestures")->capture_default_str();
  app.add_option("--evaluate-period", evaluate_period,
                 "spotter evaluation period, s (default: the spotter's)");
  app.add_option("--urdf", urdf, "hand model (default: human_hand.urdf of the package)");
  return tools::runTool(
      app, argc, argv, {},
      [&]() -> int {
        try {
          auto model = std::make_shared<core::DtwClassifier>(core::DtwClassifier::load(model_path));
          const auto hand = sim::HandModel::load(urdf.empty() ? sim::findUrdf() : urdf);
          sim::SessionConfig config;
          config.seed = seed;
          config.subject_index = subject;
          config.gestures = sim::gestureNames();
          for (int r = 0; r < repeats; ++r)
            for (const auto& g : config.gestures) {
              config.sequence.push_back(std::to_string(r % 10));
              config.sequence.push_back(g);
              if (g == "come") config.sequence.push_back(sim::kIdleToken);
            }
          sim::SessionSimulator sim(hand, config);
          std::vector<core::HandFrame> frames;
          while (!sim.finished()) frames.push_back(sim.next());

          core::GestureSpotterOptions options;
          if (evaluate_period >= 0.0) options.evaluate_period_s = evaluate_period;
          core::GestureSpotter spotter(model, options);
          std::vector<double> cpu, wall, cpu_eval;
          cpu.reserve(frames.size());
          wall.reserve(frames.size());
          int reported = 0;
          for (const auto& f : frames) {
            const std::uint64_t evaluations = spotter.counters().evaluations;
            const auto w0 = std::chrono::steady_clock::now();
            const double c0 = threadCpuUs();
            const bool got = spotter.process(f).has_value();
            const double c1 = threadCpuUs();
            const auto w1 = std::chrono::steady_clock::now();
            cpu.push_back(c1 - c0);
            wall.push_back(std::chrono::duration<double, std::micro>(w1 - w0).count());
            if (spotter.counters().evaluations != evaluations) cpu_eval.push_back(c1 - c0);
            reported += got;
          }
          reported += spotter.flush().has_value();
          const double period_us = 1e6 / config.tracking.fps;
          const auto over =
              std::count_if(wall.begin(), wall.end(), [&](double x) { return x > period_us; });
          const auto over_cpu =
              std::count_if(cpu.begin(), cpu.end(), [&](double x) { return x > period_us; });
          std::printf(
              "model %s: %d templates, %d classes; session %zu frames (%.0f s), %d gestures "
              "reported\n",
              model_path.c_str(), model->templateCount(), model->classCount(), frames.size(),
              frames.size() / config.tracking.fps, reported);
          std::printf("evaluate every %.3f s; windows %.1f..%.1f s step %.1f s\n",
                      options.evaluate_period_s, options.min_duration_s, options.max_duration_s,
                      options.duration_step_s);
          const Stats sc = stats(cpu), sw = stats(wall), se = stats(cpu_eval);
          print("per frame, thread CPU", sc);
          print("per frame, wall clock", sw);
          print("evaluation frames, CPU", se);
          std::printf("frame_period_us: %.1f\n", period_us);
          std::printf("frames_over_period_wall: %ld\nframes_over_period_cpu: %ld\n",
                      static_cast<long>(over), static_cast<long>(over_cpu));
          std::printf(
              "us_per_frame_mean: %.2f\nus_per_frame_p99: %.2f\nus_per_frame_max_cpu: %.2f\n",
              sc.mean, sc.p99, sc.max);
          std::printf("worst_frame_fraction_of_period: %.3f\n", sc.max / period_us);
        } catch (const std::exception& e) {
          std::fprintf(stderr, "bench_spotter: %s\n", e.what());
          return 1;
        }
        return 0;
      },
      {/*usage=*/2, /*failure=*/1});
}
