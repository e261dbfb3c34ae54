// evaluate: the thesis' classifier experiments (4.6, 5.6) on any recordings: trains and tests
// svm / knn / anbc (static postures) or dtw / hmm (dynamic gestures) under a protocol, with
// optional parameter search and rejection calibration, and prints the thesis-style tables.
// Needs no ROS master. The work is core/eval/evaluate_command.h; this file parses arguments.
//
//   rosrun sign_hand evaluate --train a.csv[,b.csv] [--test c.csv] [--classifier svm[,knn,...]]
//       [--format auto|frames|grt|grt-csv]          data: frame files or GRT files (header)
//       [--feature NAME] [--block N] [--max-speed M_PER_S]   static pre-processing
//       [--set digits|letters|all] [--classes c1,c2,...]
//       [--params [CLASSIFIER:]k=v,...]              e.g. C=10  knn:k=5  dtw:radius=0.5
//       [--protocol holdout|loso|kfold] [--folds K] [--seed N] [--passes N]
//       [--search] [--grid 'k=v1,v2;k2=...'] [--search-folds K]
//       [--calibrate] [--unknown c1,c2] [--validation-folds N] [--max-far PERCENT]
//       [--rejection-grid v1,v2,...]
//       [--name NAME] [--thesis auto|none|hri_digits|...] [--report out.md]
//       [--figures DIR] [--summary results.tsv] [--max-messages N]
//
// Defaults: --classifier svm, --set all, --protocol holdout, --folds 5 (loso: subject groups;
// 0 = one subject per fold), --passes 3, the classifiers' own (thesis) parameters.
// Ends with machine-readable lines (see evaluate_command.h):
//   accuracy_percent: X / predict_us_per_sample: Y / rejected: N / n_test: M
// Exit status: 0 success, 1 bad usage, 2 unreadable input or unusable data.
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <sstream>
#include <string>
#include <vector>

#include "sign_hand/classifiers/classifier_registry.h"
#include "sign_hand/classify/model_file.h"
#include "sign_hand/data/frame_file.h"
#include "sign_hand/data/grt_file.h"
#include "sign_hand/eval/evaluate_command.h"

using namespace sign_hand::core;
using namespace sign_hand::eval;

namespace {

struct UsageError : std::invalid_argument {
  using std::invalid_argument::invalid_argument;
};

std::vector<std::string> splitList(const std::string& s) {
  std::vector<std::string> out;
  std::stringstream in(s);
  std::string item;
  while (std::getline(in, item, ','))
    if (!item.empty()) out.push_back(item);
  return out;
}

double number(const std::string& flag, const std::string& v) {
  double x = 0.0;
  if (!parseModelNumber(v, &x)) throw UsageError(flag + ": '" + v + "' is not a number");
  return x;
}

int integer(const std::string& flag, const std::string& v) {
  const double x = number(flag, v);
  if (x != static_cast<int>(x)) throw UsageError(flag + ": '" + v + "' is not an integer");
  return static_cast<int>(x);
}

void usage(FILE* to) {
  std::fprintf(to,
               "usage: evaluate --train FILES [--test FILES] [--classifier svm|knn|anbc|dtw|hmm[,...]]\n"
               "                [--feature NAME] [--set digits|letters|all] [--classes LIST]\n"
               "                [--params [CLASSIFIER:]k=v,...] [--protocol holdout|loso|kfold]\n"
               "                [--folds K] [--search] [--grid 'k=v1,v2;...'] [--calibrate]\n"
               "                [--unknown LIST] [--max-far PERCENT] [--report out.md]\n"
               "                [--figures DIR] [--summary FILE.tsv] (see tools/evaluate.cpp)\n"
               "classifier parameters (--params; default shown):\n%s",
               sign_hand::core::describeClassifierKeys().c_str());
}

EvaluateOptions parseArgs(int argc, char** argv) {
  EvaluateOptions o;
  for (int i = 1; i < argc; ++i) {
    const std::string flag = argv[i];
    if (flag == "--help" || flag == "-h") {
      usage(stdout);
      std::exit(0);
    }
    if (flag == "--search") {
      o.search = true;
      continue;
    }
    if (flag == "--calibrate") {
      o.calibrate = true;
      continue;
    }
    if (i + 1 >= argc) throw UsageError(flag + " needs a value (or is unknown)");
    const std::string v = argv[++i];
    if (flag == "--train") o.train = splitList(v);
    else if (flag == "--test") o.test = splitList(v);
    else if (flag == "--format") o.format = parseEvalFileFormat(v);
    else if (flag == "--classifier") o.classifiers = splitList(v);
    else if (flag == "--feature") o.postures.feature = v;
    else if (flag == "--block") {
      const int n = integer(flag, v);
      if (n < 1) throw UsageError("--block needs a positive integer");
      o.postures.block_size = static_cast<std::size_t>(n);
    } else if (flag == "--max-speed") o.postures.max_speed = number(flag, v);
    else if (flag == "--set") o.set = v;
    else if (flag == "--classes") o.classes = splitList(v);
    else if (flag == "--params") {
      // "svm:C=10,kernel=rbf" applies to svm only; "C=10" to every classifier.
      const std::size_t colon = v.find(':');
      const std::size_t eq = v.find('=');
      if (colon != std::string::npos && (eq == std::string::npos || colon < eq))
        o.params.emplace_back(v.substr(0, colon), ClassifierParams::parse(v.substr(colon + 1)));
      else
        o.params.emplace_back("", ClassifierParams::parse(v));
    } else if (flag == "--protocol") o.protocol.protocol = parseProtocol(v);
    else if (flag == "--folds") o.protocol.folds = integer(flag, v);
    else if (flag == "--seed") o.protocol.seed = static_cast<unsigned>(integer(flag, v));
    else if (flag == "--passes") o.protocol.passes = integer(flag, v);
    else if (flag == "--grid") o.grid.push_back(parseGridProduct(v));
    else if (flag == "--search-folds") o.search_folds = integer(flag, v);
    else if (flag == "--unknown") o.unknown = splitList(v);
    else if (flag == "--validation-folds") o.validation_folds = integer(flag, v);
    else if (flag == "--max-far") o.max_far = number(flag, v);
    else if (flag == "--rejection-grid") {
      for (const std::string& x : splitList(v)) o.rejection_grid.push_back(number(flag, x));
    } else if (flag == "--name") o.name = v;
    else if (flag == "--thesis") o.thesis = v;
    else if (flag == "--report") o.report = v;
    else if (flag == "--figures") o.figures = v;
    else if (flag == "--summary") o.summary = v;
    else if (flag == "--max-messages") o.max_messages = static_cast<std::size_t>(integer(flag, v));
    else throw UsageError("unknown option " + flag);
  }
  if (o.train.empty()) throw UsageError("--train is required");
  return o;
}

}  // namespace

int main(int argc, char** argv) {
  EvaluateOptions options;
  try {
    options = parseArgs(argc, argv);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "evaluate: %s\n", e.what());
    usage(stderr);
    return 1;
  }
  try {
    return runEvaluate(options, stdout);
  } catch (const FrameFileError& e) {
    std::fprintf(stderr, "evaluate: cannot read frames: %s\n", e.what());
  } catch (const GrtFileError& e) {
    std::fprintf(stderr, "evaluate: cannot read GRT data: %s\n", e.what());
  } catch (const std::exception& e) {
    std::fprintf(stderr, "evaluate: %s\n", e.what());
  }
  return 2;
}
