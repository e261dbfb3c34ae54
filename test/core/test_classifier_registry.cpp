// The classifier registry: one row per classifier, one name each (old spellings as aliases),
// and every shipped model file loads through it.
#include <gtest/gtest.h>

#include <set>
#include <string>

#include "sign_hand/classifiers/classifier_registry.h"
#include "sign_hand/classify/knn_classifier.h"
#include "sign_hand/dynamic/gesture_feature.h"

using namespace sign_hand::core;

namespace {
std::string sourcePath(const std::string& relative) {
  return std::string(SIGN_HAND_SOURCE_DIR) + "/" + relative;
}
}  // namespace

TEST(ClassifierRegistry, OneRowAndOneNameEach) {
  EXPECT_EQ(classifierNames(), (std::vector<std::string>{"svm", "knn", "anbc", "dtw", "hmm"}));
  EXPECT_EQ(postureClassifierNames(), (std::vector<std::string>{"svm", "knn", "anbc"}));
  EXPECT_EQ(classifierNames(ClassifierKind::kGesture), (std::vector<std::string>{"dtw", "hmm"}));
  std::set<std::string> names, types;
  for (const ClassifierSpec& s : classifierRegistry()) {
    EXPECT_TRUE(names.insert(s.name).second) << s.name;
    for (const std::string& a : s.aliases) EXPECT_TRUE(names.insert(a).second) << a;
    EXPECT_TRUE(types.insert(s.model_type).second) << s.model_type;
    EXPECT_TRUE(s.make && s.load) << s.name;
    std::set<std::string> keys;
    for (const ClassifierKey& k : s.keys) EXPECT_TRUE(keys.insert(k.name).second) << k.name;
  }
  EXPECT_EQ(findClassifier("dhmm").name, "hmm");  // the old CLI spelling still works
  EXPECT_EQ(findClassifierByModelType("discrete_hmm")->name, "hmm");
  EXPECT_EQ(findClassifierByModelType("nd_dtw")->report_name, "ND-DTW");
  EXPECT_EQ(classifierReportName("knn"), "k-NN");
  EXPECT_EQ(findClassifierByModelType("nonsense"), nullptr);
  EXPECT_THROW(findClassifier("DHMM"), std::invalid_argument);
}

TEST(ClassifierRegistry, DefaultsAreTheOptionStructs) {
  const ClassifierSpec& knn = findClassifier("knn");
  EXPECT_EQ(knn.integer({}, "k"), KnnOptions{}.k);
  EXPECT_EQ(knn.number({}, "null_coeff"), KnnOptions{}.null_coeff);
  EXPECT_EQ(findClassifier("dtw").number({}, "gamma"), DtwOptions{}.rejection_gamma);
  EXPECT_EQ(findClassifier("hmm").integer({}, "states"), DhmmOptions{}.states);
  const std::string help = describeClassifierKeys();
  for (const ClassifierSpec& s : classifierRegistry())
    for (const ClassifierKey& k : s.keys)
      EXPECT_NE(help.find("  " + k.name + "="), std::string::npos) << s.name << " " << k.name;
  EXPECT_NE(describeClassifierKeys("knn").find("k=10"), std::string::npos);
}

TEST(ClassifierRegistry, KeysAreCheckedByName) {
  const ClassifierSpec& knn = findClassifier("knn");
  try {
    knn.make(ClassifierParams{{"k", "0"}});
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_EQ(std::string(e.what()), "knn: parameter 'k' = 0: must be within [1, 128]");
  }
  EXPECT_THROW(knn.make(ClassifierParams{{"C", "1"}}), std::invalid_argument);
  EXPECT_THROW(findClassifier("dtw").make(ClassifierParams{{"templates", "some"}}),
               std::invalid_argument);
  EXPECT_THROW(makePostureClassifier("dtw"), std::invalid_argument);  // a gesture classifier
  const AnyClassifier hmm = findClassifier("dhmm").make(ClassifierParams{{"states", "4"}});
  EXPECT_EQ(std::get<DhmmClassifier>(hmm).options().states, 4);
}

TEST(ClassifierRegistry, ShippedModelsLoad) {
  for (const char* m : {"hri_digits", "hri_letters", "rri_digits", "rri_letters", "hri", "rri"}) {
    const auto c = loadPostureClassifier(sourcePath(std::string("config/models/") + m + ".model"));
    EXPECT_EQ(c->type(), "svm_linear_ovo") << m;
  }
  const std::string gestures = sourcePath("config/models/gestures.model");
  const ModelFileReader file = ModelFileReader::read(gestures, {});
  const ClassifierSpec* row = findClassifierByModelType(file.section("model").word("type"));
  ASSERT_NE(row, nullptr);
  const AnyClassifier dtw = row->load(file, {kGestureFeatureName, kGestureFeatureDimension, {}, 0});
  EXPECT_TRUE(std::get<DtwClassifier>(dtw).trained());
  try {  // a gesture model is not a posture model, by file and line
    loadPostureClassifier(gestures);
    FAIL();
  } catch (const ModelFileError& e) {
    EXPECT_NE(std::string(e.what()).find("gesture model"), std::string::npos) << e.what();
  }
}
