// Choosing the DTW's per-sample pre-processing from the training data (issue 10, item 5):
// which normalisation (none, offset_first_frame, z_normalise, centre_extent), whether to
// resample every sample to a fixed length, whether a class keeps one medoid template or
// every training sample, and the warping radius, by cross-validated 1-NN accuracy on the
// training set itself, so that data from elsewhere (other people, devices, units) gets what
// suits it without anyone tuning on its test set.
//
// Folds: subject-wise when the samples name at least two subjects (each subject's samples are
// held out together; more subjects than folds share folds round-robin, in name order), else
// stratified k-fold (each class's samples dealt to the folds in turn). A fold whose training
// part leaves a class with fewer than 2 samples is skipped. At most max_per_class samples per
// class take part (evenly spaced in dataset order), to bound the cost on large sets; stage 3
// (below) takes up to max_per_class_templates.
//
// Score: the fraction of held-out samples whose nearest template is of their class, null
// rejection off (rejection is calibrated separately; it must not decide the pre-processing).
// Every candidate is trained with the base options otherwise (smoothing; radius until stage 4).
// Choice: the one-standard-error rule. The first candidate whose score is within one standard
// error of the best wins, the error being that of the two scores' difference on the same
// held-out samples (paired: sqrt(b + c - (b - c)^2 / n) / n, b and c the samples only one of
// the two gets right, at least 1 / n): candidates are tried in the order of the lists below,
// simplest first, so the thesis' setting (none, no resampling, medoid, radius 0.25 but see
// stage 4) stays unless another is clearly better (on the simulated gestures, resampling to 40
// frames scored 1.000 against 0.990 for none: one sample, and 2.5 points worse on the unseen
// test signers).
// In stages when the templates are open too:
// 1. the normalisation with medoid templates, at the recorded length (one per class cannot
//    pass by a near-copy of the held-out sample, which every-sample templates can when the
//    folds are not subject-wise: on `simulate air-writing` without subject ids, no
//    normalisation with every sample scored 1.000 in 5 stratified folds and rejected all 2080
//    samples of eight new writers);
// 2. medoid (stage 1's pick) against every sample with each normalisation stage 1 could not
//    tell from its best, at each length (a close call among medoids is decided again with the
//    templates that will be used);
// 3. when every sample won: those every-sample candidates judged again on up to
//    max_per_class_templates samples of each class, fixed lengths first (fold models with
//    about as many templates as the model; on the skeleton set the finer length pays only
//    there);
// 4. with choose_radius, the pick with each of the radii, narrowest first.
// With the templates fixed, stage 1 judges every normalisation and length with them.
#pragma once

#include <string>
#include <vector>

#include "sign_hand/dynamic/dtw_classifier.h"

namespace sign_hand::core {

struct DtwSelectionOptions {
  int folds = 5;
  int max_per_class = 40;
  // Stage 3 (every sample a template chosen): the every-sample candidates judged again on up to
  // this many samples of each class, so that the fold models have about as many templates as
  // the model will (0 or <= max_per_class: no stage 3).
  int max_per_class_templates = 150;
  std::vector<SeriesNormalisation> normalisations = {
      SeriesNormalisation::kNone, SeriesNormalisation::kOffsetFirstFrame,
      SeriesNormalisation::kZNormalise, SeriesNormalisation::kCentreExtent};
  // Resampling candidates in frames as matched, after the smoothing (resample_length =
  // frames x smoothing_factor): 0 = off; 30, the length of the skeleton 1-NN reference of
  // issue 10 (30 points, no smoothing) and of the thesis' gestures as recorded. With the
  // thesis' smoothing 5 a skeleton sample of 27-111 frames is matched as 5-22 frames;
  // resampled to 150 first, as 30, each the mean of 1-5 recorded frames.
  std::vector<int> resample_frames = {0, 30};
  // Sakoe-Chiba radii tried last (choose_radius), with the chosen pre-processing.
  std::vector<double> radii = {0.1, 0.15, 0.25};
  // Medoids generalise when a class is one way of moving; every sample when people perform a
  // class in several ways (a letter written by five people: simulate air-writing).
  std::vector<DtwTemplateSelection> templates = {DtwTemplateSelection::kClassMedoid,
                                                 DtwTemplateSelection::kAllSamples};
};

// Candidates: templates x normalisations x resample_lengths, restricted to base's own value
// where base.choose_templates / choose_normalisation / choose_resampling is false. Returns an empty
// selection (folds empty) when no fold is usable (too few samples per class). subjects: empty or
// one per sample.
DtwSelection selectDtwPreprocessing(const GestureDataset& data,
                                    const std::vector<std::string>& subjects,
                                    const DtwOptions& base,
                                    const DtwSelectionOptions& options = {});

}  // namespace sign_hand::core
