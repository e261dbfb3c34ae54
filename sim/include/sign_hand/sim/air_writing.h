// Simulated mid-air handwriting: the index fingertip's 3-D trajectory while a person writes
// the 26 upper-case letters in the air above a Leap Motion, one sample per letter written.
//
// It stands in for the kind of foreign trajectory set issue 10 measured the DTW defaults on
// (a real 26-class mid-air set, 5 training and 8 test people, index-fingertip trajectories),
// which stays held back: a check, from a fresh clone, that the defaults `evaluate` picks for
// data from elsewhere survive what differs between people. It is not that set and its
// numbers do not predict it.
//
// What a person brings (drawn per person, kept for all their samples), each an assumption,
// not fitted to recordings:
//   - where they write: offset x +-80 mm, height 180-320 mm, z +-60 mm over the device;
//   - how large: letter height 60-220 mm (log-uniform), width 0.7-1.3 of the height;
//   - the writing plane's yaw and pitch (+-25 degrees) and a slant (shear +-0.3);
//   - their tempo: 0.8-2.2 s per letter;
//   - their own version of every letter: each stroke vertex moved by 6 % of the letter size.
// What changes from one sample to the next: vertices by 3 %, a monotone time warp (+-0.2),
// 0-12 frames of near-stillness before and after, 1.5 mm of tracking jitter, and the rate at
// which the tracker delivers frames (60 Hz +- 10 %).
//
// Values: x, y, z of the fingertip in mm, Leap axes (x right, y up, z toward the user).
// Deterministic for a seed.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "sign_hand/dynamic/gesture_dataset.h"

namespace sign_hand::sim {

struct AirWritingOptions {
  int subjects = 5;
  int first_subject = 0;  // person ids "p<first>" .. ; a person's habits depend on the id only
  int samples_per_subject = 10;  // per letter
  std::uint64_t seed = 1;        // the sample-to-sample variation
};

// The 26 letters "A" .. "Z".
std::vector<std::string> airWritingLetters();

// class_names A..Z, feature_name "fingertip_position_3d", dimension 3. Samples are ordered by
// person, then repetition, then letter; `subjects_out` (optional) gets each sample's person id.
// Throws std::invalid_argument for counts below 1.
core::GestureDataset makeAirWriting(const AirWritingOptions& options,
                                    std::vector<std::string>* subjects_out = nullptr);

}  // namespace sign_hand::sim
