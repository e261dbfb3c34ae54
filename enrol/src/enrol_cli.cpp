#include "enrol_cli.h"

#include <cstdio>
#include <cstring>
#include <string>
#include <vector>

#include "sign_hand/eval/enrolment_files.h"
#include "tool_cli.h"

namespace sign_hand {

bool wantsOfflineEnrol(int argc, char** argv) {
  for (int i = 1; i < argc; ++i)
    if (!std::strcmp(argv[i], "--recording") || !std::strcmp(argv[i], "--help") ||
        !std::strcmp(argv[i], "-h"))
      return true;
  return false;
}

int runOfflineEnrol(int argc, char** argv) {
  CLI::App app(
      "enrol: adapt a posture model to a new signer from a few seconds of each posture "
      "(issue 10 item 7). Without --recording it runs as a ROS node that records them live "
      "(config/enrol.yaml, launch/enrol.launch).",
      "enrol");
  tools::configureApp(app);
  eval::EnrolmentRequest req;
  tools::addList(app, "--recording", &req.recordings,
                 "the signer's frame file(s), e.g. the recorder's or the node's")
      ->required();
  app.add_option("--model", req.model, "the base model file")->required();
  app.add_option("--name", req.name, "the signer (letters, digits, _ -): <model>.<name>.model")
      ->required();
  tools::addList(app, "--base-train", &req.base_train,
                 "SVM: its training frame files (default: the model's provenance)");
  app.add_option("--out", req.out, "the adapted model (default: beside the base)");
  app.add_option("--share", req.options.signer_share,
                 "the signer's copies / base rows (eval/enrolment.h)")
      ->check(CLI::Range(1e-4, 100.0))
      ->capture_default_str();
  app.add_option("--target-frr", req.options.target_frr,
                 "false-reject rate aimed at (default: the base model's)")
      ->check(CLI::Range(0.0, 1.0));
  app.add_flag(
      "--keep-threshold", [&req](std::int64_t) { req.options.recalibrate = false; },
      "keep the base model's rejection threshold");
  tools::addPostureOptions(app, &req.signer_preprocessing);
  return tools::runTool(
      app, argc, argv, [] {},
      [&] {
        const eval::EnrolmentReport r = eval::enrolFromFiles(req);
        for (const std::string& line : r.lines) std::printf("%s\n", line.c_str());
        std::printf("enrolled_model: %s\n", r.out.c_str());
        return 0;
      });
}

}  // namespace sign_hand
