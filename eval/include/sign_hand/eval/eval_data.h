// One labelled evaluation set, static or dynamic: what the evaluation protocols (hold-out,
// leave-subjects-out, k-fold), the parameter search and the rejection calibration split and
// feed to a classifier without caring which kind it is.
//
// Static sets hold one feature vector per sample (PostureDataset), dynamic sets one time
// series per sample (GestureDataset); `subjects` names who signed each sample, for the
// subject-wise splits ("grt" for GRT files, which do not record it).
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "sign_hand/data/posture_dataset.h"
#include "sign_hand/dynamic/gesture_dataset.h"

namespace sign_hand::eval {

struct EvalData {
  bool dynamic = false;
  core::PostureDataset postures;      // !dynamic
  core::GestureDataset gestures;      // dynamic
  std::vector<std::string> subjects;  // per sample

  static EvalData fromPostures(core::PostureDataset data);
  static EvalData fromGestures(core::GestureDataset data, std::vector<std::string> subjects);

  std::size_t size() const { return dynamic ? gestures.size() : postures.size(); }
  const std::vector<std::string>& classNames() const {
    return dynamic ? gestures.class_names : postures.class_names;
  }
  const std::vector<int>& labels() const { return dynamic ? gestures.labels : postures.labels; }
  const std::string& featureName() const {
    return dynamic ? gestures.feature_name : postures.feature_name;
  }
  // The samples `indices`, in that order, with the same classes.
  EvalData subset(const std::vector<std::size_t>& indices) const;
  // The samples of the classes `names`, relabelled to that order; the other samples are
  // dropped. A name that is not a class of the set throws std::invalid_argument, or, with
  // allow_missing, becomes a class without samples (a test set lacking a class).
  EvalData selectClasses(const std::vector<std::string>& names, bool allow_missing = false) const;
  // Appends another set of the same kind, feature and classes (throws
  // std::invalid_argument otherwise).
  void append(const EvalData& other);
  // Samples per class, indexed like classNames().
  std::vector<std::size_t> classCounts() const;
};

}  // namespace sign_hand::eval
