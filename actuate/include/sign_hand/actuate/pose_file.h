// Reads the pose table, config/poses.yaml, with yaml-cpp: the one reader the motor nodes (the
// file named by ~poses_file) and the simulator's robot A (the RRI performer) share.
//
//   hand:                          # and/or wrist:, the only top-level keys
//     "1": [0.0, 1.0, 0.0, 0.0, 0.0] # label: five finger targets, thumb..pinky
//   wrist:
//     "1": 0.5                     # label: one wrist target (or a one-element list)
//
// Labels are read as text, quoted or not (`1:` is the label "1"). Every value must be a finite
// number in [0,1], with five per hand entry and one per wrist entry; a label given twice, an
// unknown top-level key or any other shape is refused. Errors throw TableFileError naming
// file:line:column and the key.
#pragma once

#include <map>
#include <string>
#include <vector>

#include "sign_hand/actuate/serial_protocol.h"
#include "sign_hand/actuate/table_file.h"

namespace sign_hand::actuate {

struct PoseFile {
  std::map<std::string, std::vector<double>> hand;   // label -> five finger commands
  std::map<std::string, std::vector<double>> wrist;  // label -> one wrist command

  const std::map<std::string, std::vector<double>>& group(JointGroup g) const {
    return g == JointGroup::kWrist ? wrist : hand;
  }
};

PoseFile readPoseFile(const std::string& path);
// The same for YAML text; `source_name` stands for the file in messages.
PoseFile parsePoseFile(const std::string& text, const std::string& source_name);

}  // namespace sign_hand::actuate
