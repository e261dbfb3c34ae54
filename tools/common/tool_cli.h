// What the offline tools share on their command lines (CLI11): the option groups for the data
// set and its pre-processing, comma-separated lists, and one mapping from errors to exit codes.
//
// A tool builds a CLI::App, adds its options (these groups and its own), and hands it to
// runTool() with two steps: `check` turns the parsed values into the tool's options (an
// exception there is a usage error) and `run` does the work (an exception there is a failure).
#pragma once

#include <CLI/CLI.hpp>

#include <cstddef>
#include <functional>
#include <stdexcept>
#include <string>
#include <vector>

#include "sign_hand/classify/classifier_params.h"
#include "sign_hand/data/posture_dataset.h"

namespace sign_hand::tools {

// A bad command line found after parsing (a value CLI11 cannot check, a bad combination).
struct UsageError : std::invalid_argument {
  using std::invalid_argument::invalid_argument;
};

// The exit status of the three outcomes besides success (0, also for --help).
struct ExitCodes {
  int usage = 1;    // bad command line (CLI11's parse errors, UsageError, anything from `check`)
  int failure = 2;  // unreadable input, unusable data, anything thrown by `run`
};

// An app with the tools' conventions: a repeated single-valued option keeps its last value
// (as the tools' old flag loops did), and --help lists every option with its default.
void configureApp(CLI::App& app);

// "a,b,,c" -> {a, b, c}.
std::vector<std::string> splitList(const std::string& text);

// A comma-separated list option, split as splitList(); a repeated option appends.
CLI::Option* addList(CLI::App& app, const std::string& name, std::vector<std::string>* out,
                     const std::string& help);

// The static-posture pre-processing (data/posture_dataset.h): --feature, --block-seconds,
// --block (frames; sets --block-seconds 0), --min-partial-block, --max-speed,
// --reject-multiple-hands, in the help section "Pre-processing".
void addPostureOptions(CLI::App& app, core::PostureDatasetOptions* options);

// The rejection every classifier's training picks (classifiers/classifier_registry.h):
// --rejection calibrated|thesis and --target-frr, in the help section "Rejection"; as
// classifier parameters (rejection=..., target_frr=...; empty when not given).
struct RejectionOptions {
  std::string preset;      // "" (the registry's default: calibrated), calibrated or thesis
  double target_frr = -1;  // < 0: the registry's default
  core::ClassifierParams params() const;
};
void addRejectionOptions(CLI::App& app, RejectionOptions* options);

// The data set: --train (required) and --test file lists, --max-messages, in the help section
// "Data set".
struct DataFiles {
  std::vector<std::string> train, test;
  std::size_t max_messages = 10;
};
void addDataFiles(CLI::App& app, DataFiles* files, bool test_required = false);

// Parses argv into `app`, calls check() then run(), and maps what is thrown to `codes`: the
// message goes to stderr as "<app name>: <what>" (frame and GRT files: "cannot read ...").
int runTool(CLI::App& app, int argc, char** argv, const std::function<void()>& check,
            const std::function<int()>& run, ExitCodes codes = {});

}  // namespace sign_hand::tools
