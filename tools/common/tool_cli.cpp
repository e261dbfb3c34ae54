#include "tool_cli.h"

#include <algorithm>
#include <cstdio>
#include <exception>

#include "sign_hand/data/frame_file.h"
#include "sign_hand/data/grt_file.h"

namespace sign_hand::tools {

void configureApp(CLI::App& app) {
  app.option_defaults()->multi_option_policy(CLI::MultiOptionPolicy::TakeLast);
  app.get_formatter()->column_width(34);
}

std::vector<std::string> splitList(const std::string& text) {
  std::vector<std::string> out;
  std::size_t start = 0;
  while (start <= text.size()) {
    const std::size_t comma = std::min(text.find(',', start), text.size());
    if (comma > start) out.push_back(text.substr(start, comma - start));
    start = comma + 1;
  }
  return out;
}

CLI::Option* addList(CLI::App& app, const std::string& name, std::vector<std::string>* out,
                     const std::string& help) {
  return app
      .add_option_function<std::vector<std::string>>(
          name,
          [out](const std::vector<std::string>& items) {
            for (const std::string& s : items)
              if (!s.empty()) out->push_back(s);
          },
          help)
      ->delimiter(',')
      ->type_name("A,B,..")
      ->multi_option_policy(CLI::MultiOptionPolicy::TakeAll);
}

void addPostureOptions(CLI::App& app, core::PostureDatasetOptions* o) {
  const std::string group = "Pre-processing";
  app.add_option("--feature", o->feature, "posture feature (features/posture_feature.h)")
      ->capture_default_str()
      ->group(group);
  app.add_option("--block-seconds", o->block_seconds,
                 "seconds of still frames averaged into one refined sample (0: --block frames)")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str()
      ->group(group);
  app.add_option_function<std::size_t>(
         "--block",
         [o](std::size_t frames) {
           o->block_size = frames;
           o->block_seconds = 0.0;  // a block in frames replaces the one in seconds
         },
         "frames averaged into one refined sample (instead of --block-seconds)")
      ->check(CLI::PositiveNumber)
      ->group(group);
  app.add_option("--min-partial-block", o->min_partial_block,
                 "a recording's last, partial block is kept when it fills this fraction")
      ->check(CLI::Range(0.0, 1.0))
      ->capture_default_str()
      ->group(group);
  app.add_option("--max-speed", o->max_speed, "static gate: fastest palm or fingertip, m/s")
      ->capture_default_str()
      ->group(group);
  app.add_flag("--reject-multiple-hands", o->validation.reject_multiple_hands,
               "drop frames with more than one hand in view")
      ->group(group);
}

core::ClassifierParams RejectionOptions::params() const {
  core::ClassifierParams p;
  if (!preset.empty()) p.set("rejection", preset);
  if (target_frr >= 0) p.set("target_frr", target_frr);
  return p;
}

void addRejectionOptions(CLI::App& app, RejectionOptions* o) {
  const std::string group = "Rejection";
  app.add_option("--rejection", o->preset,
                 "calibrated (default: the threshold from held-out subjects of the training "
                 "data, at --target-frr) or thesis (the thesis' fixed thresholds)")
      ->check(CLI::IsMember({"calibrated", "thesis"}))
      ->group(group);
  app.add_option("--target-frr", o->target_frr,
                 "false-reject rate the calibration aims at, a fraction (default 0.02)")
      ->check(CLI::Range(0.0, 0.5))
      ->group(group);
}

void addDataFiles(CLI::App& app, DataFiles* files, bool test_required) {
  const std::string group = "Data set";
  addList(app, "--train", &files->train, "training files")->required()->group(group);
  CLI::Option* test = addList(app, "--test", &files->test, "test files")->group(group);
  if (test_required) test->required();
  app.add_option("--max-messages", files->max_messages,
                 "dropped-row messages printed per file (the rest are counted)")
      ->capture_default_str()
      ->group(group);
}

int runTool(CLI::App& app, int argc, char** argv, const std::function<void()>& check,
            const std::function<int()>& run, ExitCodes codes) {
  const std::string name = app.get_name();
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    std::fprintf(stderr, "%s: %s\nRun with --help for the options.\n", name.c_str(), e.what());
    return codes.usage;
  }
  try {
    if (check) check();
  } catch (const std::exception& e) {
    std::fprintf(stderr, "%s: %s\nRun with --help for the options.\n", name.c_str(), e.what());
    return codes.usage;
  }
  try {
    return run();
  } catch (const UsageError& e) {
    std::fprintf(stderr, "%s: %s\n", name.c_str(), e.what());
    return codes.usage;
  } catch (const core::FrameFileError& e) {
    std::fprintf(stderr, "%s: cannot read frames: %s\n", name.c_str(), e.what());
  } catch (const core::GrtFileError& e) {
    std::fprintf(stderr, "%s: cannot read GRT data: %s\n", name.c_str(), e.what());
  } catch (const std::exception& e) {
    std::fprintf(stderr, "%s: %s\n", name.c_str(), e.what());
  }
  return codes.failure;
}

}  // namespace sign_hand::tools
