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
//       [--search] [--grid 'k=v1,v2;k2=...'] [--search-folds K] [--search-kfold]
//       [--rejection calibrated|thesis] [--target-frr F]      every classifier's rejection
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
#include "sign_hand/eval/eval_loader.h"
#include "sign_hand/eval/evaluate_command.h"
#include "sign_hand/eval/experiment.h"
#include "sign_hand/eval/parameter_search.h"
#include "tool_cli.h"

using namespace sign_hand::core;
using namespace sign_hand::eval;
namespace tools = sign_hand::tools;

namespace {

// What CLI11 reads as text, converted by the evaluation code's own parsers in check().
struct Text {
  tools::RejectionOptions rejection;
  std::string format, protocol;
  std::vector<std::string> params, grid, rejection_grid;
};

void addOptions(CLI::App& app, EvaluateOptions& o, tools::DataFiles& files, Text& t) {
  tools::addDataFiles(app, &files);
  app.add_option("--format", t.format, "data files: auto, frames, grt or grt-csv (default auto)")
      ->group("Data set");
  tools::addPostureOptions(app, &o.postures);
  app.add_option("--set", o.set, "static postures: digits, letters or all")->capture_default_str();
  tools::addList(app, "--classes", &o.classes, "explicit classes (overrides --set)");
  tools::addList(app, "--unknown", &o.unknown, "classes presented as unknowns (--calibrate)")
      ->group("Rejection calibration");
  o.classifiers.clear();
  tools::addList(app, "--classifier", &o.classifiers, "svm, knn, anbc, dtw, hmm (default svm)");
  app.add_option("--params", t.params,
                 "[CLASSIFIER:]k=v,... e.g. C=10  knn:k=5  dtw:radius=0.5; may be repeated")
      ->multi_option_policy(CLI::MultiOptionPolicy::TakeAll);
  const std::string protocol = "Protocol";
  app.add_option("--protocol", t.protocol, "holdout, loso or kfold (default holdout)")
      ->group(protocol);
  app.add_option("--folds", o.protocol.folds,
                 "folds (loso: subject groups; 0 = one subject per fold)")
      ->capture_default_str()
      ->group(protocol);
  app.add_option("--seed", o.protocol.seed, "fold assignment seed")
      ->capture_default_str()
      ->group(protocol);
  app.add_option("--passes", o.protocol.passes, "timing passes over the test set")
      ->capture_default_str()
      ->group(protocol);
  const std::string search = "Parameter search";
  app.add_flag("--search", o.search, "search the classifier's parameter grid")->group(search);
  app.add_option("--grid", t.grid, "'k=v1,v2;k2=...' (a product; may be repeated)")
      ->multi_option_policy(CLI::MultiOptionPolicy::TakeAll)
      ->group(search);
  app.add_option("--search-folds", o.search_folds,
                 "subject groups of the search's leave-subjects-out (k with --search-kfold)")
      ->capture_default_str()
      ->group(search);
  app.add_flag("--search-kfold", o.search_kfold,
               "validate the search by stratified k-fold instead of by subjects")
      ->group(search);
  tools::addRejectionOptions(app, &t.rejection);
  const std::string calibration = "Rejection calibration";
  app.add_flag("--calibrate", o.calibrate, "calibrate the rejection threshold (hold-out)")
      ->group(calibration);
  app.add_option("--validation-folds", o.validation_folds, "1/N of the training subjects validate")
      ->capture_default_str()
      ->group(calibration);
  app.add_option("--max-far", o.max_far,
                 "largest false-acceptance rate, percent (default: balanced)")
      ->group(calibration);
  tools::addList(app, "--rejection-grid", &t.rejection_grid, "the thresholds to sweep")
      ->group(calibration);
  const std::string output = "Output";
  app.add_option("--name", o.name, "experiment name (file names; default from the thesis)")
      ->group(output);
  app.add_option("--thesis", o.thesis, "thesis experiment: auto, none, hri_digits, ...")
      ->capture_default_str()
      ->group(output);
  app.add_option("--report", o.report, "Markdown report to write")->group(output);
  app.add_option("--figures", o.figures, "directory for the PNG figures")->group(output);
  app.add_option("--summary", o.summary, "TSV to append one line per classifier to")->group(output);
}

void check(EvaluateOptions& o, const tools::DataFiles& files, const Text& t) {
  o.train = files.train;
  o.test = files.test;
  o.max_messages = files.max_messages;
  if (o.classifiers.empty()) o.classifiers = {"svm"};
  if (!t.format.empty()) o.format = parseEvalFileFormat(t.format);
  if (!t.protocol.empty()) o.protocol.protocol = parseProtocol(t.protocol);
  // --rejection / --target-frr first: --params may still override them per classifier.
  if (!t.rejection.params().values.empty()) o.params.emplace_back("", t.rejection.params());
  for (const std::string& v : t.params) {
    // "svm:C=10,kernel=rbf" applies to svm only; "C=10" to every classifier.
    const std::size_t colon = v.find(':');
    const std::size_t eq = v.find('=');
    if (colon != std::string::npos && (eq == std::string::npos || colon < eq))
      o.params.emplace_back(v.substr(0, colon), ClassifierParams::parse(v.substr(colon + 1)));
    else
      o.params.emplace_back("", ClassifierParams::parse(v));
  }
  for (const std::string& g : t.grid) o.grid.push_back(parseGridProduct(g));
  for (const std::string& x : t.rejection_grid) {
    double v = 0.0;
    if (!parseModelNumber(x, &v))
      throw tools::UsageError("--rejection-grid: '" + x + "' is not a number");
    o.rejection_grid.push_back(v);
  }
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app("evaluate: the thesis' classifier experiments (4.6, 5.6) on any recordings",
               "evaluate");
  tools::configureApp(app);
  app.footer("classifier parameters (--params [CLASSIFIER:]k=v,...; default shown):\n" +
             sign_hand::core::describeClassifierKeys());
  EvaluateOptions options;
  tools::DataFiles files;
  Text text;
  addOptions(app, options, files, text);
  return tools::runTool(
      app, argc, argv, [&] { check(options, files, text); },
      [&] { return runEvaluate(options, stdout); });
}
