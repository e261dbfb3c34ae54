// Robot A of the RRI mode (thesis 4.1): the printed robot hand (urdf/robot_hand.urdf) signing a
// label by moving to the pose table's command for it (config/poses.yaml, what the motor nodes
// send robot B), with the robot's constraints: one tendon per finger, no spreading, a thumb
// that cannot reach the little finger, the wrist's +-45 deg. The static dataset generator and
// the session simulator render its frames through the same LeapSimulator as a human's.
#pragma once

#include <array>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "sign_hand/actuate/pose_file.h"
#include "sign_hand/sim/hand_model.h"
#include "sign_hand/sim/random.h"
#include "sign_hand/sim/robot_hand.h"
#include "sign_hand/sim/subject.h"

namespace sign_hand::sim {

// Motor commands, [0,1]: five fingers (thumb..pinky; 1 open) and the wrist (0.5 = 0 deg).
struct RobotCommand {
  std::array<double, core::kFingerCount> hand{};
  double wrist = 0.5;
};

class RobotPerformer {
 public:
  // Commands are clamped to [0,1] and then into the URDF's soft limits, as the motor nodes do.
  // Throws std::invalid_argument naming the pose file and label for an RRI label missing from
  // either table or a hand entry without five values.
  RobotPerformer(RobotHand hand, const actuate::PoseFile& poses, const std::string& poses_source);
  static std::shared_ptr<const RobotPerformer> load(const std::string& urdf_path,
                                                    const std::string& poses_path);
  // urdf/robot_hand.urdf and config/poses.yaml of the sign_hand package (findUrdf,
  // findConfigFile).
  static std::shared_ptr<const RobotPerformer> loadDefault();

  // Throws std::invalid_argument naming the known labels.
  const RobotCommand& command(const std::string& label) const;
  // The hand at `command`, the servos landing within subject.style.repeat_sd_rad of each
  // commanded joint angle per recording (variation: nullptr = exactly).
  HandPose pose(const RobotCommand& command, const SubjectParams& subject, Rng* variation) const;
  // Forearm roll for the placement: the wrist joint plus the session's mounting offset.
  double wristRoll(const RobotCommand& command, const SubjectParams& subject, Rng* variation) const;

  const RobotHand& hand() const { return hand_; }
  const HandModel& model() const { return hand_.model(); }
  // "urdf/robot_hand.urdf, config/poses.yaml" style provenance for dataset headers.
  std::string describe() const;

 private:
  RobotHand hand_;
  std::map<std::string, RobotCommand> commands_;
  std::string poses_source_;
};

}  // namespace sign_hand::sim
