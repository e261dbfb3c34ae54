// Choosing the DTW's per-sample pre-processing from the training data (issue 10, item 5):
// which normalisation (none, offset_first_frame, z_normalise, centre_extent) and whether to
// resample every sample to a fixed length, by cross-validated 1-NN accuracy on the training
// set itself, so that data from elsewhere (other people, devices, units) gets what suits it
// without anyone tuning on its test set.
//
// Folds: subject-wise when the samples name at least two subjects (each subject's samples are
// held out together; more subjects than folds share folds round-robin, in name order), else
// stratified k-fold (each class's samples dealt to the folds in turn). A fold whose training
// part leaves a class with fewer than 2 samples is skipped. At most max_per_class samples per
// class take part (evenly spaced in dataset order), to bound the cost on large sets.
//
// Score: the fraction of held-out samples whose nearest template is of their class, null
// rejection off (rejection is calibrated separately; it must not decide the pre-processing).
// Every candidate is trained with the base options otherwise (radius, smoothing, templates).
// Choice: the one-standard-error rule. The first candidate whose score is within one standard
// error (sqrt(p (1 - p) / n) of the best score p over n held-out samples, at least 1 / n) of
// the best wins: candidates are tried in the order of the lists below, simplest first, so the
// thesis' setting (none, no resampling) stays unless another is clearly better (on the
// simulated gestures, resampling to 40 frames scored 1.000 against 0.990 for none: one sample,
// and 2.5 points worse on the unseen test signers).
#pragma once

#include <string>
#include <vector>

#include "sign_hand/dynamic/dtw_classifier.h"

namespace sign_hand::core {

struct DtwSelectionOptions {
  int folds = 5;
  int max_per_class = 40;
  std::vector<SeriesNormalisation> normalisations = {
      SeriesNormalisation::kNone, SeriesNormalisation::kOffsetFirstFrame,
      SeriesNormalisation::kZNormalise, SeriesNormalisation::kCentreExtent};
  std::vector<int> resample_lengths = {0, 40};  // 40: the mid-air reference of issue 10
};

// Candidates: normalisations x resample_lengths, restricted to base's own value where
// base.choose_normalisation / base.choose_resampling is false. Returns an empty selection
// (folds empty) when no fold is usable (too few samples per class). subjects: empty or one
// per sample.
DtwSelection selectDtwPreprocessing(const GestureDataset& data,
                                    const std::vector<std::string>& subjects,
                                    const DtwOptions& base,
                                    const DtwSelectionOptions& options = {});

}  // namespace sign_hand::core
