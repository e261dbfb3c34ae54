// Reads the gesture trajectories, config/trajectories.yaml, with yaml-cpp (the reader the
// motor nodes use for ~trajectories_file):
//
//   "grab":                          # gesture name, quoted or not (`no:` is the name "no")
//     hand:                          # and/or wrist:
//       - {time: 0.0, pose: "5"}     # a label of the pose table, or
//       - {time: 0.9, targets: [1.0, 0.5, 1.0, 1.0, 1.0]}   # explicit targets
//
// The whole file is checked, both groups: each keyframe a map of time (a finite number >= 0)
// and pose (text) or targets (a number or a list of finite numbers in [0,1]); no other keys.
// Shape errors throw TableFileError naming file:line:column and the key. What needs the pose
// table (pose labels, target counts) and the time order is buildTrajectory()'s check, whose
// messages name gesture and keyframe (the node prefixes the file).
#pragma once

#include <map>
#include <string>
#include <vector>

#include "sign_hand/actuate/table_file.h"
#include "sign_hand/actuate/trajectory_table.h"

namespace sign_hand::actuate {

struct TrajectoryFile {
  TrajectorySpecs hand, wrist;        // gesture -> keyframes, for the gestures that give the group
  std::vector<std::string> gestures;  // every gesture of the file

  const TrajectorySpecs& group(JointGroup g) const {
    return g == JointGroup::kWrist ? wrist : hand;
  }
};

TrajectoryFile readTrajectoryFile(const std::string& path);
TrajectoryFile parseTrajectoryFile(const std::string& text, const std::string& source_name);

}  // namespace sign_hand::actuate
