// Stand-in people for a gesture file that names none (GRT time-series files): the file's
// samples split into groups of similar samples by where the movement happens and how large it
// is (each sample's mean frame and per-dimension extent, standardised over the file, k-means).
// One person's samples share a place and a size whatever they sign, so a group is mostly one
// person's (or one session's); it is then held out as a subject would be.
//
// Why: the DTW's pre-processing choice and its rejection calibration validate on held-out
// subjects (issue 10 items 1 and 5). Without subjects they fell back to stratified folds, in
// which a person's other repetitions of a class, at the same place and size, are always in the
// training part: on `simulate air-writing` in one file the choice then took no normalisation
// with every sample a template (cross-validated 1.000) and the calibrated model rejected every
// sample of eight new writers. Samples unlike the training ones by place and size are what a
// new person brings; holding them out asks the question the folds should ask.
#pragma once

#include <string>
#include <vector>

#include "sign_hand/dynamic/gesture_dataset.h"

namespace sign_hand::eval {

// One name per sample, "similar_<g>" with g in [0, groups). A file with fewer than 2 * groups
// samples is dealt round-robin instead (too few to cluster). Deterministic. Throws
// std::invalid_argument for groups < 2.
std::vector<std::string> similarSampleGroups(const core::GestureDataset& data, int groups);

}  // namespace sign_hand::eval
