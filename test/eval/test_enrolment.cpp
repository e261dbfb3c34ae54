// Enrolling a new signer (eval/enrolment.h, issue 10 item 7): in a constructed case where the
// base model gets most of a new person's postures wrong, the model adapted on a few of their
// rows gets their held-out rows right, for every posture classifier; the signer's rows are
// weighted by replication; the threshold is recalibrated on the signer's held-out rows; the
// adapted model is saved beside the base, never over it.
#include <gtest/gtest.h>

#include <random>
#include <string>
#include <vector>

#include "sign_hand/classifiers/classifier_registry.h"
#include "sign_hand/eval/enrolment.h"

using namespace sign_hand::core;
using namespace sign_hand::eval;

namespace {

// Three classes in 2-D. The base subjects sign them at the usual centres; the new signer signs
// every posture 1.25 to the right (a hand of another size): their "a" lies past the middle
// between the others' "a" and "b", so the base model calls most of it "b".
const double kBase[3][2] = {{0, 0}, {2, 0}, {1, 1.7}};
const double kSigner[3][2] = {{1.25, 0}, {3.25, 0}, {2.25, 1.7}};

PostureDataset blobs(const double (&centre)[3][2], int first_subject, int subjects, int per_class,
                     unsigned seed, const std::string& prefix = "s") {
  PostureDataset d;
  d.feature_name = "blobs";
  d.feature_units = "m";
  d.dimension = 2;
  d.class_names = {"a", "b", "c"};
  std::mt19937 rng(seed);
  std::normal_distribution<double> noise(0.0, 0.18);
  for (int s = first_subject; s < first_subject + subjects; ++s)
    for (int c = 0; c < 3; ++c)
      for (int i = 0; i < per_class; ++i) {
        const double x[2] = {centre[c][0] + noise(rng), centre[c][1] + noise(rng)};
        d.add(x, c, prefix + std::to_string(s));
      }
  return d;
}

PostureDataset emptyDatasetFor(const PostureDataset& d) {
  PostureDataset out = d;
  out.features.clear();
  out.labels.clear();
  out.subjects.clear();
  return out;
}

// Rejected predictions count as wrong.
double accuracy(const PostureClassifier& m, const PostureDataset& test) {
  std::size_t right = 0;
  for (std::size_t i = 0; i < test.size(); ++i) {
    const Prediction p = m.predict(test.row(i));
    if (!p.rejected && p.label == test.labels[i]) ++right;
  }
  return static_cast<double>(right) / static_cast<double>(test.size());
}

}  // namespace

TEST(Enrolment, AdaptedModelBeatsTheBaseOnTheSignersHeldOutRows) {
  const PostureDataset base_data = blobs(kBase, 0, 6, 40, 1);
  const PostureDataset enrol = blobs(kSigner, 0, 1, 20, 2, "new");  // a few seconds
  const PostureDataset held = blobs(kSigner, 0, 1, 100, 3, "new");  // later, never trained on
  for (const std::string name : {"svm", "knn", "anbc"}) {
    SCOPED_TRACE(name);
    std::unique_ptr<PostureClassifier> base = makePostureClassifier(name, {{"reject", "0.5"}});
    base->train(base_data);
    const double before = accuracy(*base, held);
    EXPECT_LT(before, 0.7);

    PostureDataset rows;
    if (name == "svm")
      EXPECT_FALSE(modelTrainingRows(*base, &rows));  // an SVM file keeps support vectors only
    else
      ASSERT_TRUE(modelTrainingRows(*base, &rows));
    const PostureDataset& from = name == "svm" ? base_data : rows;
    EXPECT_EQ(from.size(), base_data.size());

    const EnrolmentResult r = enrolSigner(*base, from, enrol, "new");
    ASSERT_TRUE(r.model);
    EXPECT_EQ(r.classifier, name);
    EXPECT_EQ(r.model->classNames(), base->classNames());
    const double after = accuracy(*r.model, held);
    // ANBC fits one Gaussian per class over both styles, which spans the gap between them.
    EXPECT_GT(after, name == "anbc" ? 0.7 : 0.9)
        << "base " << before << ", threshold " << r.threshold;
    EXPECT_GT(after, before + 0.25);
    // Replication: 60 signer rows, copies 0.2 of 720 base rows: 144 / 60 -> 2 copies each.
    EXPECT_EQ(r.replication, 2);
    EXPECT_EQ(r.signer_rows, 60u);
    EXPECT_EQ(r.base_rows, 720u);
    // The threshold was recalibrated on the signer's 60 held-out rows at the default 2 %.
    EXPECT_EQ(r.calibration_rows, 60u);
    EXPECT_LE(r.heldout_frr, 0.02 + 1e-12);
    EXPECT_DOUBLE_EQ(r.model->rejectionThreshold(), r.threshold);
    EXPECT_TRUE(r.model->rejectionCalibration().calibrated());
    EXPECT_DOUBLE_EQ(r.model->rejectionCalibration().target_frr, 0.02);
    EXPECT_NE(r.model->rejectionCalibration().validation.find("enrolment of new"),
              std::string::npos);
  }
}

TEST(Enrolment, WeightingAndFewRowsKeepTheBaseThreshold) {
  const PostureDataset base_data = blobs(kBase, 0, 4, 30, 4);
  std::unique_ptr<PostureClassifier> base = makePostureClassifier("svm", {{"reject", "0.6"}});
  base->train(base_data);
  // 9 rows (3 a class), copies a quarter of the 360 base rows: 10 copies; too few to
  // recalibrate.
  const PostureDataset few = blobs(kSigner, 0, 1, 3, 5, "p");
  EnrolmentOptions o;
  o.signer_share = 0.25;
  const EnrolmentResult r = enrolSigner(*base, base_data, few, "p", o);
  EXPECT_EQ(r.replication, 10);
  EXPECT_EQ(r.calibration_rows, 0u);
  EXPECT_DOUBLE_EQ(r.threshold, 0.6);
  EXPECT_DOUBLE_EQ(r.model->rejectionThreshold(), 0.6);
  // The cap.
  o.signer_share = 100.0;
  o.max_replication = 7;
  EXPECT_EQ(enrolSigner(*base, base_data, few, "p", o).replication, 7);
  // A signer who left out a class: the class is kept from the base rows, and named.
  PostureDataset two = emptyDatasetFor(few);
  for (std::size_t i = 0; i < few.size(); ++i)
    if (few.labels[i] != 2) two.add(few.row(i), few.labels[i], "p");
  const EnrolmentResult partial = enrolSigner(*base, base_data, two, "p");
  EXPECT_EQ(partial.model->classNames(), base->classNames());
  EXPECT_EQ(partial.signer_classes_missing, (std::vector<std::string>{"c"}));
}

TEST(Enrolment, RefusesMismatchedOrEmptyData) {
  const PostureDataset base_data = blobs(kBase, 0, 3, 20, 6);
  std::unique_ptr<PostureClassifier> base = makePostureClassifier("anbc");
  base->train(base_data);
  PostureDataset empty = emptyDatasetFor(base_data);
  EXPECT_THROW(enrolSigner(*base, base_data, empty, "p"), std::invalid_argument);
  PostureDataset other = blobs(kSigner, 0, 1, 5, 7);
  other.class_names = {"a", "b", "x"};
  EXPECT_THROW(enrolSigner(*base, base_data, other, "p"), std::invalid_argument);
  other = blobs(kSigner, 0, 1, 5, 7);
  other.feature_name = "thesis_distances_9d";
  EXPECT_THROW(enrolSigner(*base, base_data, other, "p"), std::invalid_argument);
  std::unique_ptr<PostureClassifier> untrained = makePostureClassifier("svm");
  EXPECT_THROW(enrolSigner(*untrained, base_data, base_data, "p"), std::invalid_argument);
}

TEST(Enrolment, TheAdaptedModelGoesBesideTheBase) {
  EXPECT_EQ(enrolledModelPath("config/models/hri_letters.model", "p01"),
            "config/models/hri_letters.p01.model");
  EXPECT_EQ(enrolledModelPath("/tmp/base", "anna-2"), "/tmp/base.anna-2.model");
  for (const std::string bad : {"", "model", "a b", "../x", "p.1"})
    EXPECT_THROW(enrolledModelPath("hri.model", bad), std::invalid_argument) << bad;
}
