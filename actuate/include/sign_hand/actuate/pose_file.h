// Reads config/poses.yaml without ROS, for the programs that need the pose table but no
// parameter server (the RRI simulator's robot A performs the table's commands). The nodes
// keep reading it from ROS parameters (motor_node.cpp); this reader accepts only the file's
// own shape, so a file both can read is one the parameter server reads the same way:
//
//   hand:                      # or wrist:, the two top-level keys
//     "1": [0.0, 1.0, 0, 0, 0]  # a quoted or bare label, then a number or a [list]
//
// '#' starts a comment. Anything else is an error naming file:line.
#pragma once

#include <map>
#include <stdexcept>
#include <string>
#include <vector>

namespace sign_hand::actuate {

class PoseFileError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct PoseFile {
  std::map<std::string, std::vector<double>> hand;   // label -> five finger commands
  std::map<std::string, std::vector<double>> wrist;  // label -> one wrist command
};

PoseFile readPoseFile(const std::string& path);
PoseFile parsePoseFile(const std::string& text, const std::string& source_name);

}  // namespace sign_hand::actuate
