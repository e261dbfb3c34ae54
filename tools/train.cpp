// train: the static-posture training of thesis 4.2-4.4 from frame files to a model file,
// then the test-set evaluation of 4.6.
//
//   rosrun sign_hand train --train a.csv[,b.csv] --test c.csv --out hri.model
//       [--classifier svm|knn|anbc] [--params key=value,...]
//       [--feature sightline_pose_35d] [--classes 0,1,...,9,A,B]
//       [--block-seconds 0.08 | --block N] [--min-partial-block 0.5]
//       [--rejection calibrated|thesis] [--target-frr 0.02]
//       [--max-speed 0.010] [--C 1] [--k 10] [--reject 0.8] [--seed 1]
//       [--subset digits=0,1,2,3,4,5,6,7,8,9 ...] [--max-messages 10] [--reject-multiple-hands]
//       [--adaptive]
//
// --classifier picks the model (thesis 4.4: the multi-class SVM, k-NN or ANBC; default svm);
// --params passes any classifier parameter of the classifier registry (k=5,scaling=1 ...);
// --C, --k, --reject and --seed are shorthands for C=, k=, reject=, seed=.
// Rejection (issue 10): by default the threshold is calibrated on the training data, whole
// training subjects held out in turn, so that --target-frr of their known samples are
// rejected; it is saved with the target in the model's [rejection] section. --rejection
// thesis keeps the thesis' fixed threshold (SVM 0.8); --reject P sets one.
// A class with too few training rows for the classifier (anbc: 2) is skipped, named.
// --adaptive (anbc with buffer=N): the test set is predicted in file order with the ANBC's
// adaptive mode (predictAndAdapt), as the live system would meet the new signer; the model
// file is the one trained, before adaptation.
//
// Prints what the pre-processing dropped and why, the per-class accuracy and the confusion
// matrix in the layout of thesis Tables 4.5/4.6 (rows original class, columns predicted),
// and ends with machine-readable lines:
//   accuracy_percent: X     (rejected test samples count as wrong)
//   accepted_accuracy_percent: Y
//   predict_us_per_sample: T   (mean wall time of one predict(), over >= 0.2 s of passes)
//   rejected: N
//   n_test: M
// Exit status: 0 success, 1 bad usage, 2 unreadable input or unusable data.
#include <svm.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "sign_hand/classifiers/classifier_registry.h"
#include "sign_hand/classify/anbc_classifier.h"
#include "sign_hand/classify/model_file.h"
#include "sign_hand/classify/svm_classifier.h"
#include "sign_hand/data/frame_file.h"
#include "sign_hand/data/posture_dataset.h"
#include "sign_hand/eval/eval_data.h"
#include "sign_hand/eval/evaluation.h"
#include "sign_hand/eval/frr_calibration.h"
#include "tool_cli.h"

using namespace sign_hand::core;
using namespace sign_hand::eval;
namespace tools = sign_hand::tools;

namespace {

struct Args {
  tools::DataFiles files;
  std::string out;
  std::vector<std::string> classes;
  PostureDatasetOptions dataset;
  std::string classifier = "svm";
  tools::RejectionOptions rejection;
  std::vector<std::string> params_text;                         // --params, in order
  std::vector<std::pair<std::string, std::string>> shorthands;  // --C --k --reject --seed
  ClassifierParams params;
  std::vector<std::string> subset_text;
  std::vector<std::pair<std::string, std::vector<std::string>>> subsets;
  bool adaptive = false;
};

std::string joinList(const std::vector<std::string>& v, const char* sep = ",") {
  std::string s;
  for (const std::string& x : v) s += (s.empty() ? "" : sep) + x;
  return s;
}

void addOptions(CLI::App& app, Args& a) {
  tools::addDataFiles(app, &a.files);
  tools::addPostureOptions(app, &a.dataset);
  tools::addRejectionOptions(app, &a.rejection);
  app.add_option("--out", a.out, "model file to write")->required();
  tools::addList(app, "--classes", &a.classes,
                 "classes to train (default: every label of the training files)");
  app.add_option("--classifier", a.classifier, "svm, knn or anbc (thesis 4.4)")
      ->capture_default_str();
  app.add_option("--params", a.params_text,
                 "classifier parameters key=value,... (svm: C kernel seed; knn: k scaling "
                 "null_rejection null_coeff; anbc: gamma null_rejection scaling buffer "
                 "adapt_every; all: reject); may be repeated")
      ->multi_option_policy(CLI::MultiOptionPolicy::TakeAll);
  for (const char* key : {"C", "k", "reject", "seed"})
    app.add_option_function<std::string>(
        std::string("--") + key,
        [&a, key](const std::string& v) { a.shorthands.emplace_back(key, v); },
        std::string("shorthand for --params ") + key + "=VALUE");
  app.add_option("--subset", a.subset_text,
                 "NAME=c1,c2,...: also report the accuracy over these classes; may be repeated")
      ->multi_option_policy(CLI::MultiOptionPolicy::TakeAll);
  app.add_flag("--adaptive", a.adaptive,
               "anbc with buffer=N: predict the test set in file order with adaptation");
}

// The values CLI11 cannot check: parameters (by the classifier factory), subsets, --adaptive.
void checkArgs(Args& a) {
  a.params = a.rejection.params();
  for (const std::string& text : a.params_text)
    for (const auto& [key, value] : ClassifierParams::parse(text).values) a.params.set(key, value);
  for (const auto& [key, value] : a.shorthands) a.params.set(key, value);
  for (const std::string& v : a.subset_text) {
    const std::size_t eq = v.find('=');
    if (eq == std::string::npos || eq == 0)
      throw tools::UsageError("--subset needs NAME=c1,c2,...");
    a.subsets.emplace_back(v.substr(0, eq), tools::splitList(v.substr(eq + 1)));
  }
  makePostureClassifier(a.classifier, a.params);  // unknown names, keys and values: usage error
  if (a.adaptive && (a.classifier != "anbc" || a.params.integer("buffer", 0) <= 0))
    throw tools::UsageError("--adaptive needs --classifier anbc with a buffer (--params buffer=N)");
}

// Reads and concatenates frame files, reporting dropped rows (first messages, then counts).
// Throws FrameFileError for a file that cannot be read at all.
std::vector<LabelledFrame> readFrames(const std::vector<std::string>& paths, const char* role,
                                      std::size_t max_messages) {
  std::vector<LabelledFrame> all;
  for (const std::string& path : paths) {
    FrameFileReadOptions options;
    options.max_errors = max_messages;
    const FrameFileReadResult r = readFrameFile(path, options);
    std::printf("%s file %s: %zu rows, %zu frames, %zu rows dropped\n", role, path.c_str(),
                r.rows_read, r.frames.size(), r.rows_dropped);
    for (const std::string& e : r.errors) std::printf("  dropped: %s\n", e.c_str());
    if (r.rows_dropped > r.errors.size())
      std::printf("  ... and %zu more dropped rows\n", r.rows_dropped - r.errors.size());
    all.insert(all.end(), r.frames.begin(), r.frames.end());
  }
  return all;
}

void printReport(const char* role, const PostureDatasetReport& r) {
  std::printf("%s pre-processing: %zu frames in %zu groups -> %zu refined rows\n", role,
              r.frames_in, r.groups, r.rows);
  std::printf("  dropped invalid: %s\n", r.defects.summary().c_str());
  std::printf(
      "  dropped moving (velocity gate): %zu, unknown label: %zu, incomplete last block: %zu "
      "(partial last blocks kept: %zu)\n",
      r.frames_moving, r.frames_unknown_label, r.frames_incomplete_block, r.partial_blocks_kept);
}

std::vector<int> indicesOf(const std::vector<std::string>& names,
                           const std::vector<std::string>& all) {
  std::vector<int> out;
  for (const std::string& n : names) {
    int found = -1;
    for (std::size_t i = 0; i < all.size(); ++i)
      if (all[i] == n) found = static_cast<int>(i);
    if (found < 0) throw std::invalid_argument("--subset class '" + n + "' is not a model class");
    out.push_back(found);
  }
  return out;
}

int run(const Args& a) {
  // ---- training set
  const std::vector<LabelledFrame> train_frames =
      readFrames(a.files.train, "train", a.files.max_messages);
  PostureDatasetReport train_report;
  PostureDataset train = buildPostureDataset(train_frames, a.classes, a.dataset, &train_report);
  printReport("train", train_report);
  {
    std::vector<std::string> skipped;
    train = skipSparseClasses(train, minRowsPerClass(a.classifier), a.classifier, &skipped);
    for (const std::string& s : skipped) std::printf("%s\n", s.c_str());
  }
  std::printf("classes (%zu): %s\n", train.class_names.size(),
              joinList(train.class_names, " ").c_str());
  {
    const std::vector<std::size_t> counts = train.classCounts();
    std::printf("training rows per class:");
    for (std::size_t c = 0; c < counts.size(); ++c)
      std::printf(" %s=%zu", train.class_names[c].c_str(), counts[c]);
    std::printf("\n");
  }

  // The rejection threshold: calibrated on held-out training subjects, or as given.
  ClassifierParams params = a.params;
  RejectionCalibration calibration;
  const RejectionPolicy policy = rejectionPolicy(a.classifier, a.params);
  if (policy.calibrated) {
    const FrrCalibration c = calibrateToTargetFrr(a.classifier, a.params,
                                                  EvalData::fromPostures(train), policy.target_frr);
    std::printf("%s\n", c.summary().c_str());
    params.set(c.key, c.value);
    calibration = c.record();
  }
  const std::unique_ptr<PostureClassifier> model = makePostureClassifier(a.classifier, params);
  model->setRejectionCalibration(calibration);
  if (auto* svm = dynamic_cast<SvmPostureClassifier*>(model.get()))
    svm->setProvenance({{"train_files", joinList(a.files.train, " ")},
                        {"block_seconds", formatModelNumber(a.dataset.block_seconds)},
                        {"block_size", std::to_string(a.dataset.block_size)},
                        {"min_partial_block", formatModelNumber(a.dataset.min_partial_block)},
                        {"max_speed", formatModelNumber(a.dataset.max_speed)},
                        {"train_rows", std::to_string(train.size())}});
  const PostureClassifier& classifier = *model;
  model->train(train);
  model->save(a.out);
  std::printf("model: %s (%s, parameters '%s', reject below %.4g%s, %zu training rows)\n",
              a.out.c_str(), classifier.type().c_str(), params.str().c_str(),
              classifier.rejectionThreshold(), calibration.calibrated() ? " (calibrated)" : "",
              train.size());
  if (auto* svm = dynamic_cast<const SvmPostureClassifier*>(model.get()))
    std::printf("  %d support vectors\n", svm->libsvmModel().l);

  // Training-set accuracy (the thesis' own first check, 4.4).
  {
    ConfusionMatrix m(classifier.classNames());
    for (std::size_t i = 0; i < train.size(); ++i)
      m.add(train.labels[i], classifier.predict(train.row(i)));
    std::printf("training-set accuracy: %.2f %% (rejected %zu)\n", m.accuracyPercent(),
                m.rejected());
  }

  if (a.files.test.empty()) {
    std::printf("no --test files: evaluation skipped\n");
    return 0;
  }

  // ---- test set, through the same pre-processing
  const std::vector<LabelledFrame> test_frames =
      readFrames(a.files.test, "test", a.files.max_messages);
  PostureDatasetReport test_report;
  const PostureDataset test =
      buildPostureDataset(test_frames, classifier.classNames(), a.dataset, &test_report);
  printReport("test", test_report);
  if (test.size() == 0) {
    std::fprintf(stderr, "train: the test files yield no usable rows\n");
    return 2;
  }
  ConfusionMatrix m(classifier.classNames());
  std::vector<Prediction> predictions(test.size());
  // Whole passes over the test set until at least 0.2 s have gone by, so that the per-sample
  // time of a fast classifier is not one noisy sub-millisecond reading.
  std::size_t passes = 0;
  double elapsed_us = 0.0;
  const auto start = std::chrono::steady_clock::now();
  do {
    if (a.adaptive) {
      // One pass only: adaptation changes the model, a second pass would not be the same test.
      auto& anbc = dynamic_cast<AnbcClassifier&>(*model);
      for (std::size_t i = 0; i < test.size(); ++i)
        predictions[i] = anbc.predictAndAdapt(test.row(i));
    } else {
      for (std::size_t i = 0; i < test.size(); ++i)
        predictions[i] = classifier.predict(test.row(i));
    }
    ++passes;
    elapsed_us =
        std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - start).count();
  } while (elapsed_us < 2e5 && !a.adaptive);
  const double predict_us = elapsed_us / static_cast<double>(passes * test.size());
  for (std::size_t i = 0; i < test.size(); ++i) m.add(test.labels[i], predictions[i]);

  std::printf("\n== all classes: accuracy per class (cf. thesis Tables 4.5/4.9/4.13/4.15)\n%s",
              m.formatAccuracyTable().c_str());
  std::printf(
      "\n== all classes: confusion matrix, rows original class, columns predicted (cf. Table "
      "4.6)\n%s",
      m.formatConfusion().c_str());
  for (const auto& [name, labels] : a.subsets) {
    const std::vector<int> rows = indicesOf(labels, classifier.classNames());
    std::printf("\n== subset %s: accuracy per class\n%s", name.c_str(),
                m.formatAccuracyTable(rows).c_str());
    std::printf("\n== subset %s: confusion matrix\n%s", name.c_str(),
                m.formatConfusion(rows).c_str());
    std::printf("subset_accuracy_percent %s: %.2f\n", name.c_str(), m.accuracyPercent(rows));
  }
  std::printf("\naccuracy_percent: %.2f\n", m.accuracyPercent());
  std::printf("accepted_accuracy_percent: %.2f\n", m.acceptedAccuracyPercent());
  std::printf("predict_us_per_sample: %.3f\n", predict_us);
  std::printf("rejected: %zu\n", m.rejected());
  std::printf("n_test: %zu\n", m.total());
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app(
      "train: static-posture training (thesis 4.2-4.4) from frame files to a model "
      "file, then the test-set evaluation of 4.6",
      "train");
  tools::configureApp(app);
  std::string keys = "classifier parameters (--params key=value,...; default shown):\n";
  for (const std::string& name : postureClassifierNames()) keys += describeClassifierKeys(name);
  app.footer(keys);
  Args args;
  addOptions(app, args);
  return tools::runTool(
      app, argc, argv, [&] { checkArgs(args); }, [&] { return run(args); });
}
