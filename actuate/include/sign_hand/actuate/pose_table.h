// Label -> joint targets for one joint group (the hand's five fingers or the wrist), built from
// the map of config/poses.yaml (read by pose_file.h), or any other; this class validates them.
//
// Fingers: 0 closed, 1 open, thumb..pinky. Wrist: 0 = -45 deg, 0.5 = 0 deg, 1 = +45 deg.
#pragma once

#include <cstddef>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "sign_hand/actuate/link_log.h"
#include "sign_hand/actuate/serial_protocol.h"

namespace sign_hand::actuate {

// Clamps each finite value to [0,1]; true if anything changed. Non-finite values are left
// alone: they are refused (allFinite) before clamping, never turned into an end stop.
bool clampTargets(std::vector<double>& targets);
bool allFinite(const std::vector<double>& targets);

class PoseTable {
 public:
  explicit PoseTable(JointGroup group) : group_(group) {}

  // Builds the table. Entries with the wrong number of values are skipped with an error;
  // out-of-range values are clamped with a warning naming the label and joint. Returns the
  // number of entries accepted.
  std::size_t load(const std::map<std::string, std::vector<double>>& entries, const LogFn& log);

  // The targets for `label`, or nullopt (and the miss is counted) when the table lacks it.
  std::optional<std::vector<double>> lookup(const std::string& label) const;

  JointGroup group() const { return group_; }
  std::size_t size() const { return poses_.size(); }
  std::size_t misses() const { return misses_; }
  std::vector<std::string> labels() const;

  // "thumb", "index", ... for the hand, "wrist" for the wrist.
  static std::string jointName(JointGroup group, std::size_t joint);

 private:
  JointGroup group_;
  std::map<std::string, std::vector<double>> poses_;
  mutable std::size_t misses_ = 0;
};

}  // namespace sign_hand::actuate
