// train: the static-posture training of thesis 4.2-4.4 from frame files to a model file,
// then the test-set evaluation of 4.6.
//
//   rosrun sign_hand train --train a.csv[,b.csv] --test c.csv --out hri.model
//       [--classifier svm|knn|anbc] [--params key=value,...]
//       [--feature thesis_distances_9d] [--classes 0,1,...,9,A,B] [--block 10]
//       [--max-speed 0.010] [--C 1] [--k 10] [--reject 0.8] [--seed 1]
//       [--subset digits=0,1,2,3,4,5,6,7,8,9 ...] [--max-messages 10] [--reject-multiple-hands]
//       [--adaptive]
//
// --classifier picks the model (thesis 4.4: the multi-class SVM, k-NN or ANBC; default svm);
// --params passes any classifier parameter of the classifier registry (k=5,scaling=1 ...);
// --C, --k, --reject and --seed are shorthands for C=, k=, reject=, seed=.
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

#include "sign_hand/classify/anbc_classifier.h"
#include "sign_hand/classifiers/classifier_registry.h"
#include "sign_hand/eval/evaluation.h"
#include "sign_hand/classify/model_file.h"
#include "sign_hand/classify/svm_classifier.h"
#include "sign_hand/data/frame_file.h"
#include "sign_hand/data/posture_dataset.h"

using namespace sign_hand::core;
using namespace sign_hand::eval;

namespace {

struct Args {
  std::vector<std::string> train, test;
  std::string out;
  std::vector<std::string> classes;
  PostureDatasetOptions dataset;
  std::string classifier = "svm";
  ClassifierParams params;
  std::vector<std::pair<std::string, std::vector<std::string>>> subsets;
  std::size_t max_messages = 10;
  bool adaptive = false;
};

std::vector<std::string> splitList(const std::string& s) {
  std::vector<std::string> out;
  std::stringstream in(s);
  std::string item;
  while (std::getline(in, item, ','))
    if (!item.empty()) out.push_back(item);
  return out;
}

std::string joinList(const std::vector<std::string>& v, const char* sep = ",") {
  std::string s;
  for (const std::string& x : v) s += (s.empty() ? "" : sep) + x;
  return s;
}

void usage(FILE* to) {
  std::fprintf(
      to,
      "usage: train --train a.csv[,b.csv] [--test c.csv[,d.csv]] --out model\n"
      "             [--classifier svm|knn|anbc] [--params key=value,...]\n"
      "             [--feature NAME] [--classes 0,1,...] [--block N] [--max-speed M_PER_S]\n"
      "             [--C X] [--k N] [--reject P] [--seed N] [--subset NAME=c1,c2,...]\n"
      "             [--max-messages N] [--reject-multiple-hands] [--adaptive]\n"
      "defaults: --classifier svm, --feature thesis_distances_9d, --classes every label of\n"
      "          the training files, --block 10, --max-speed 0.010, --reject 0.8; classifier\n"
      "          parameters as the thesis/GRT\n"
      "parameters (--params key=value,...; default shown):\n");
  for (const std::string& name : postureClassifierNames())
    std::fprintf(to, "%s", describeClassifierKeys(name).c_str());
}

double number(const std::string& flag, const std::string& v) {
  double x = 0.0;
  if (!parseModelNumber(v, &x)) throw std::invalid_argument(flag + ": '" + v + "' is not a number");
  return x;
}

Args parseArgs(int argc, char** argv) {
  Args a;
  for (int i = 1; i < argc; ++i) {
    const std::string flag = argv[i];
    if (flag == "--help" || flag == "-h") {
      usage(stdout);
      std::exit(0);
    }
    if (flag == "--adaptive") {
      a.adaptive = true;
      continue;
    }
    if (flag == "--reject-multiple-hands") {
      a.dataset.validation.reject_multiple_hands = true;
      continue;
    }
    if (i + 1 >= argc) throw std::invalid_argument(flag + " needs a value");
    const std::string v = argv[++i];
    if (flag == "--train")
      a.train = splitList(v);
    else if (flag == "--test")
      a.test = splitList(v);
    else if (flag == "--out")
      a.out = v;
    else if (flag == "--feature")
      a.dataset.feature = v;
    else if (flag == "--classes")
      a.classes = splitList(v);
    else if (flag == "--block") {
      const double n = number(flag, v);
      if (n < 1 || n != static_cast<double>(static_cast<long>(n)))
        throw std::invalid_argument("--block needs a positive integer");
      a.dataset.block_size = static_cast<std::size_t>(n);
    } else if (flag == "--max-speed")
      a.dataset.max_speed = number(flag, v);
    else if (flag == "--classifier")
      a.classifier = v;
    else if (flag == "--params") {
      for (const auto& [key, value] : ClassifierParams::parse(v).values) a.params.set(key, value);
    } else if (flag == "--C" || flag == "--k" || flag == "--reject" || flag == "--seed")
      a.params.set(flag.substr(2), v);
    else if (flag == "--max-messages")
      a.max_messages = static_cast<std::size_t>(number(flag, v));
    else if (flag == "--subset") {
      const std::size_t eq = v.find('=');
      if (eq == std::string::npos || eq == 0)
        throw std::invalid_argument("--subset needs NAME=c1,c2,...");
      a.subsets.emplace_back(v.substr(0, eq), splitList(v.substr(eq + 1)));
    } else
      throw std::invalid_argument("unknown option " + flag);
  }
  if (a.train.empty()) throw std::invalid_argument("--train is required");
  if (a.out.empty()) throw std::invalid_argument("--out is required");
  makePostureClassifier(a.classifier, a.params);  // unknown names, keys and values: usage error
  if (a.adaptive && (a.classifier != "anbc" || a.params.integer("buffer", 0) <= 0))
    throw std::invalid_argument("--adaptive needs --classifier anbc with a buffer (--params buffer=N)");
  return a;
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
      "  dropped moving (velocity gate): %zu, unknown label: %zu, incomplete last block: %zu\n",
      r.frames_moving, r.frames_unknown_label, r.frames_incomplete_block);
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
  const std::vector<LabelledFrame> train_frames = readFrames(a.train, "train", a.max_messages);
  PostureDatasetReport train_report;
  const PostureDataset train =
      buildPostureDataset(train_frames, a.classes, a.dataset, &train_report);
  printReport("train", train_report);
  std::printf("classes (%zu): %s\n", train.class_names.size(),
              joinList(train.class_names, " ").c_str());
  {
    const std::vector<std::size_t> counts = train.classCounts();
    std::printf("training rows per class:");
    for (std::size_t c = 0; c < counts.size(); ++c)
      std::printf(" %s=%zu", train.class_names[c].c_str(), counts[c]);
    std::printf("\n");
  }

  const std::unique_ptr<PostureClassifier> model = makePostureClassifier(a.classifier, a.params);
  if (auto* svm = dynamic_cast<SvmPostureClassifier*>(model.get()))
    svm->setProvenance({{"train_files", joinList(a.train, " ")},
                        {"block_size", std::to_string(a.dataset.block_size)},
                        {"max_speed", formatModelNumber(a.dataset.max_speed)},
                        {"train_rows", std::to_string(train.size())}});
  const PostureClassifier& classifier = *model;
  model->train(train);
  model->save(a.out);
  std::printf("model: %s (%s, parameters '%s', reject below %.2f, %zu training rows)\n",
              a.out.c_str(), classifier.type().c_str(), a.params.str().c_str(),
              classifier.rejectionThreshold(), train.size());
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

  if (a.test.empty()) {
    std::printf("no --test files: evaluation skipped\n");
    return 0;
  }

  // ---- test set, through the same pre-processing
  const std::vector<LabelledFrame> test_frames = readFrames(a.test, "test", a.max_messages);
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
      for (std::size_t i = 0; i < test.size(); ++i) predictions[i] = anbc.predictAndAdapt(test.row(i));
    } else {
      for (std::size_t i = 0; i < test.size(); ++i) predictions[i] = classifier.predict(test.row(i));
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
  Args args;
  try {
    args = parseArgs(argc, argv);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "train: %s\n", e.what());
    usage(stderr);
    return 1;
  }
  try {
    return run(args);
  } catch (const FrameFileError& e) {
    std::fprintf(stderr, "train: cannot read frames: %s\n", e.what());
  } catch (const ModelFileError& e) {
    std::fprintf(stderr, "train: %s\n", e.what());
  } catch (const std::exception& e) {
    std::fprintf(stderr, "train: %s\n", e.what());
  }
  return 2;
}
