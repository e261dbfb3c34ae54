#include "sign_hand/actuate/trajectory_table.h"

#include <cmath>
#include <cstdio>
#include <utility>

namespace sign_hand::actuate {
namespace {

void report(const LogFn& log, LogLevel level, const std::string& message) {
  if (log) log(level, message);
}

}  // namespace

std::optional<Trajectory> buildTrajectory(const std::string& gesture,
                                          const std::vector<KeyframeSpec>& keyframes,
                                          const PoseTable& poses, const LogFn& log) {
  const std::string where = "trajectory '" + gesture + "' (" + jointGroupName(poses.group()) + ")";
  if (keyframes.empty()) {
    report(log, LogLevel::kError, where + " has no keyframes; ignored");
    return std::nullopt;
  }
  const std::size_t expected = static_cast<std::size_t>(jointCount(poses.group()));
  Trajectory trajectory;
  for (std::size_t k = 0; k < keyframes.size(); ++k) {
    const KeyframeSpec& spec = keyframes[k];
    const std::string at = where + " keyframe " + std::to_string(k);
    if (!std::isfinite(spec.time) || spec.time < 0.0) {
      report(log, LogLevel::kError, at + ": time must be a finite number >= 0; gesture ignored");
      return std::nullopt;
    }
    if (k == 0 && spec.time != 0.0) {
      // The gesture starts when its label arrives; a later first keyframe would leave the
      // motors without a target until then.
      report(log, LogLevel::kError, at + ": the first keyframe must be at time 0; gesture ignored");
      return std::nullopt;
    }
    if (k > 0 && !(spec.time > trajectory.keyframes.back().time)) {
      report(log, LogLevel::kError,
             at + ": time " + std::to_string(spec.time) +
                 " s is not after the previous keyframe's; gesture ignored");
      return std::nullopt;
    }
    if (!spec.pose.empty() && !spec.targets.empty()) {
      report(log, LogLevel::kError,
             at + ": give either a pose or targets, not both; gesture ignored");
      return std::nullopt;
    }
    Keyframe frame;
    frame.time = spec.time;
    if (spec.targets.empty()) {
      std::optional<std::vector<double>> pose = poses.lookup(spec.pose);
      if (!pose) {
        report(log, LogLevel::kError,
               at + ": unknown pose '" + spec.pose + "' (config/poses.yaml); gesture ignored");
        return std::nullopt;
      }
      frame.targets = std::move(*pose);  // already clamped by the pose table
    } else {
      if (spec.targets.size() != expected) {
        report(log, LogLevel::kError,
               at + ": " + std::to_string(spec.targets.size()) + " targets, the " +
                   jointGroupName(poses.group()) + " needs " + std::to_string(expected) +
                   "; gesture ignored");
        return std::nullopt;
      }
      for (std::size_t j = 0; j < spec.targets.size(); ++j)
        if (!std::isfinite(spec.targets[j])) {
          report(log, LogLevel::kError,
                 at + ": " + PoseTable::jointName(poses.group(), j) + " = " +
                     std::to_string(spec.targets[j]) + " is not a finite number; gesture ignored");
          return std::nullopt;
        }
      frame.targets = spec.targets;
      for (std::size_t j = 0; j < frame.targets.size(); ++j) {
        std::vector<double> one{frame.targets[j]};
        if (clampTargets(one)) {
          char buf[64];
          std::snprintf(buf, sizeof(buf), " = %g is outside [0,1]; clamped to %g", frame.targets[j],
                        one[0]);
          report(log, LogLevel::kWarn, at + ": " + PoseTable::jointName(poses.group(), j) + buf);
        }
        frame.targets[j] = one[0];
      }
    }
    trajectory.keyframes.push_back(std::move(frame));
  }
  return trajectory;
}

std::size_t TrajectoryTable::load(const TrajectorySpecs& specs, const PoseTable& poses,
                                  const LogFn& log) {
  trajectories_.clear();
  if (poses.group() != group_) {
    // Pose labels would resolve to the other node's joints.
    report(log, LogLevel::kError,
           std::string("the ") + jointGroupName(group_) + " trajectory table was given the " +
               jointGroupName(poses.group()) + " pose table; no trajectories loaded");
    return 0;
  }
  for (const auto& [gesture, keyframes] : specs) {
    std::optional<Trajectory> t = buildTrajectory(gesture, keyframes, poses, log);
    if (t) trajectories_[gesture] = std::move(*t);
  }
  return trajectories_.size();
}

const Trajectory* TrajectoryTable::find(const std::string& gesture) const {
  const auto it = trajectories_.find(gesture);
  return it == trajectories_.end() ? nullptr : &it->second;
}

std::vector<std::string> TrajectoryTable::gestures() const {
  std::vector<std::string> out;
  for (const auto& kv : trajectories_) out.push_back(kv.first);
  return out;
}

}  // namespace sign_hand::actuate
