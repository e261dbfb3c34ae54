// Gesture name -> Trajectory for one joint group, built from the keyframe lists of
// config/trajectories.yaml (read by trajectory_file.h). This class checks what needs the pose
// table (labels, target counts) and the time order, and resolves pose labels through it.
#pragma once

#include <cstddef>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "sign_hand/actuate/link_log.h"
#include "sign_hand/actuate/pose_table.h"
#include "sign_hand/actuate/serial_protocol.h"
#include "sign_hand/actuate/trajectory.h"

namespace sign_hand::actuate {

// One keyframe as written in the config: a time and either a pose label or explicit targets.
struct KeyframeSpec {
  double time = 0.0;
  std::string pose;             // a label of config/poses.yaml; used when targets is empty
  std::vector<double> targets;  // explicit targets (jointCount(group) values)
};
using TrajectorySpecs = std::map<std::string, std::vector<KeyframeSpec>>;

// Validates one gesture's keyframes: at least one; times finite, the first 0, strictly
// increasing; each either a known pose or the right number of targets, not both. Errors drop the
// gesture (reported, naming gesture and keyframe); out-of-range targets are clamped with a
// warning naming gesture, keyframe and joint.
std::optional<Trajectory> buildTrajectory(const std::string& gesture,
                                          const std::vector<KeyframeSpec>& keyframes,
                                          const PoseTable& poses, const LogFn& log);

class TrajectoryTable {
 public:
  explicit TrajectoryTable(JointGroup group) : group_(group) {}

  // Builds the table with buildTrajectory(); returns the number of gestures accepted. `poses`
  // must be of this table's joint group (else an error, and nothing is loaded).
  std::size_t load(const TrajectorySpecs& specs, const PoseTable& poses, const LogFn& log);

  // The gesture's trajectory, or null when the table lacks it.
  const Trajectory* find(const std::string& gesture) const;

  JointGroup group() const { return group_; }
  std::size_t size() const { return trajectories_.size(); }
  std::vector<std::string> gestures() const;

 private:
  JointGroup group_;
  std::map<std::string, Trajectory> trajectories_;
};

}  // namespace sign_hand::actuate
