// Enrolment from files (eval/enrolment_files.h, the `enrol` tool's ROS-free path and what its
// node runs): a base model file and a simulated new signer's recording in, the adapted model
// beside the base; the base file is never touched or replaced; an SVM's training set is
// found through --base-train or refused with what to do.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>
#include <vector>

#include "sign_hand/classifiers/classifier_registry.h"
#include "sign_hand/classify/anbc_classifier.h"
#include "sign_hand/data/frame_file.h"
#include "sign_hand/data/posture_dataset.h"
#include "sign_hand/eval/enrolment_files.h"
#include "sign_hand/sim/hand_model.h"
#include "sign_hand/sim/static_dataset.h"
#include "test_util.h"

using namespace sign_hand;
using sign_hand::test::readAll;
using sign_hand::test::tempPath;

namespace {

const std::vector<std::string> kLabels{"A", "B", "C"};

std::vector<core::LabelledFrame> simulated(int first, int subjects, int frames) {
  static const sim::HandModel hand =
      sim::HandModel::load(std::string(SIGN_HAND_SOURCE_DIR) + "/urdf/human_hand.urdf");
  sim::StaticDatasetConfig c;
  c.first_subject = first;
  c.subjects = subjects;
  c.frames_per_position = frames;
  c.labels = kLabels;
  c.positions = {"centre", "up"};
  return sim::generateStaticDataset(hand, c);
}

}  // namespace

TEST(EnrolmentFiles, AdaptsABaseModelFromARecordingAndWritesItBeside) {
  const std::string dir = tempPath("enrol_files");
  std::filesystem::create_directories(dir);
  const std::vector<core::LabelledFrame> train = simulated(0, 2, 60);
  const core::PostureDataset rows = core::buildPostureDataset(train, kLabels);
  std::unique_ptr<core::PostureClassifier> anbc = core::makePostureClassifier("anbc");
  anbc->train(rows);
  const std::string base = dir + "/hri_abc.model";
  anbc->save(base);
  const std::string before = readAll(base);
  const std::string recording = dir + "/s40_enrol.csv";
  core::writeFrameFile(recording, simulated(40, 1, 48));

  eval::EnrolmentRequest req;
  req.model = base;
  req.recordings = {recording};
  req.name = "s40";
  EXPECT_EQ(eval::checkEnrolmentRequest(req), kLabels);
  const eval::EnrolmentReport r = eval::enrolFromFiles(req);
  EXPECT_EQ(r.out, dir + "/hri_abc.s40.model");
  EXPECT_EQ(readAll(base), before);  // the base untouched
  const std::unique_ptr<core::PostureClassifier> adapted = core::loadPostureClassifier(r.out);
  EXPECT_EQ(adapted->type(), "anbc");
  EXPECT_EQ(adapted->classNames(), kLabels);
  EXPECT_EQ(r.result.base_rows, rows.size());
  EXPECT_GT(r.result.signer_rows, 10u);
  // ANBC keeps its training rows: base rows plus the signer's copies.
  EXPECT_EQ(dynamic_cast<const core::AnbcClassifier&>(*adapted).trainingSamples(),
            rows.size() + r.result.signer_rows * static_cast<std::size_t>(r.result.replication));
  EXPECT_EQ(adapted->rejectionThreshold(), r.result.threshold);
  EXPECT_LE(r.result.threshold, anbc->rejectionThreshold());

  // Never over the base, nor from an unusable recording.
  req.out = base;
  EXPECT_THROW(eval::enrolFromFiles(req), std::invalid_argument);
  EXPECT_THROW(eval::checkEnrolmentRequest(req), std::invalid_argument);
  EXPECT_EQ(readAll(base), before);
  req.out.clear();
  req.recordings = {dir + "/missing.csv"};
  EXPECT_THROW(eval::enrolFromFiles(req), core::FrameFileError);
  req.recordings = {recording};
  req.name = "../s40";
  EXPECT_THROW(eval::checkEnrolmentRequest(req), std::invalid_argument);

  // An SVM keeps only support vectors: without its training files it is refused before any
  // recording (the node checks at start), with them it adapts.
  std::unique_ptr<core::PostureClassifier> svm = core::makePostureClassifier("svm");
  svm->train(rows);
  const std::string svm_base = dir + "/svm_abc.model";
  svm->save(svm_base);
  req.model = svm_base;
  req.name = "s40";
  try {
    eval::checkEnrolmentRequest(req);
    ADD_FAILURE() << "an SVM without training files was accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("--base-train"), std::string::npos) << e.what();
  }
  const std::string train_file = dir + "/train.csv";
  core::writeFrameFile(train_file, train);
  req.base_train = {train_file};
  const eval::EnrolmentReport s = eval::enrolFromFiles(req);
  EXPECT_EQ(s.out, dir + "/svm_abc.s40.model");
  EXPECT_EQ(s.result.base_rows, rows.size());
  EXPECT_EQ(core::loadPostureClassifier(s.out)->classNames(), kLabels);
}
