// The error of the YAML table readers (pose_file.h, trajectory_file.h): the message names the
// file, the line and column (1-based), and the key, e.g.
//   config/poses.yaml:31:8: hand '7': 1.5 is outside [0,1]
#pragma once

#include <stdexcept>

namespace sign_hand::actuate {

class TableFileError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace sign_hand::actuate
