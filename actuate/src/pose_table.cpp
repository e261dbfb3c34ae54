#include "sign_hand/actuate/pose_table.h"

#include <cmath>
#include <cstdio>

namespace sign_hand::actuate {

bool clampTargets(std::vector<double>& targets) {
  bool changed = false;
  for (double& t : targets) {
    if (!std::isfinite(t)) continue;  // not a number to clamp: refused by allFinite's callers
    const double c = std::min(1.0, std::max(0.0, t));
    if (c != t) changed = true;
    t = c;
  }
  return changed;
}

bool allFinite(const std::vector<double>& targets) {
  for (double t : targets)
    if (!std::isfinite(t)) return false;
  return true;
}

std::string PoseTable::jointName(JointGroup group, std::size_t joint) {
  static const char* const kFingers[] = {"thumb", "index", "middle", "ring", "pinky"};
  if (group == JointGroup::kWrist) return "wrist";
  return joint < 5 ? kFingers[joint] : "joint " + std::to_string(joint);
}

std::size_t PoseTable::load(const std::map<std::string, std::vector<double>>& entries,
                            const LogFn& log) {
  poses_.clear();
  const std::size_t expected = static_cast<std::size_t>(jointCount(group_));
  for (const auto& [label, values] : entries) {
    if (values.size() != expected) {
      if (log)
        log(LogLevel::kError, "pose '" + label + "' has " + std::to_string(values.size()) +
                                  " values, the " + jointGroupName(group_) + " needs " +
                                  std::to_string(expected) + "; ignored");
      continue;
    }
    if (!allFinite(values)) {
      if (log) {
        std::size_t j = 0;
        while (std::isfinite(values[j])) ++j;
        log(LogLevel::kError, "pose '" + label + "': " + jointName(group_, j) + " = " +
                                  std::to_string(values[j]) + " is not a finite number; ignored");
      }
      continue;
    }
    std::vector<double> clamped = values;
    for (std::size_t j = 0; j < clamped.size(); ++j) {
      std::vector<double> one{clamped[j]};
      if (clampTargets(one) && log) {
        char buf[160];
        std::snprintf(buf, sizeof(buf), "pose '%s': %s = %g is outside [0,1]; clamped to %g",
                      label.c_str(), jointName(group_, j).c_str(), clamped[j], one[0]);
        log(LogLevel::kWarn, buf);
      }
      clamped[j] = one[0];
    }
    poses_[label] = std::move(clamped);
  }
  return poses_.size();
}

std::optional<std::vector<double>> PoseTable::lookup(const std::string& label) const {
  const auto it = poses_.find(label);
  if (it == poses_.end()) {
    ++misses_;
    return std::nullopt;
  }
  return it->second;
}

std::vector<std::string> PoseTable::labels() const {
  std::vector<std::string> out;
  for (const auto& kv : poses_) out.push_back(kv.first);
  return out;
}

}  // namespace sign_hand::actuate
