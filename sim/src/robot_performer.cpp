#include "sign_hand/sim/robot_performer.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "sign_hand/sim/posture_library.h"

namespace sign_hand::sim {
namespace {

double limited(double command, const std::pair<double, double>& range) {
  if (!std::isfinite(command)) command = 0.0;
  return std::clamp(std::clamp(command, 0.0, 1.0), range.first, range.second);
}

}  // namespace

RobotPerformer::RobotPerformer(RobotHand hand, const actuate::PoseFile& poses,
                               const std::string& source)
    : hand_(std::move(hand)), poses_source_(source) {
  for (const auto& [label, values] : poses.hand) {
    if (values.size() != core::kFingerCount)
      throw std::invalid_argument(source + ": hand pose '" + label + "' has " +
                                  std::to_string(values.size()) + " values, the hand needs 5");
    RobotCommand c;
    for (int f = 0; f < core::kFingerCount; ++f)
      c.hand[f] = limited(values[f], hand_.commandRange(hand_.finger(f)));
    const auto w = poses.wrist.find(label);
    if (w != poses.wrist.end()) {
      if (w->second.size() != 1)
        throw std::invalid_argument(source + ": wrist pose '" + label + "' must be one value");
      c.wrist = limited(w->second[0], hand_.commandRange(hand_.wrist()));
    }
    commands_[label] = c;
  }
  for (const std::string& label : postureLabels(Mode::kRri)) {
    if (!poses.hand.count(label) || !poses.wrist.count(label))
      throw std::invalid_argument(
          source + ": RRI posture '" + label +
          "' needs both a hand and a wrist pose (robot A signs it with them)");
  }
}

std::shared_ptr<const RobotPerformer> RobotPerformer::load(const std::string& urdf_path,
                                                           const std::string& poses_path) {
  return std::make_shared<const RobotPerformer>(RobotHand::load(urdf_path),
                                                actuate::readPoseFile(poses_path), poses_path);
}

std::shared_ptr<const RobotPerformer> RobotPerformer::loadDefault() {
  return load(findUrdf("robot_hand.urdf"), findConfigFile("poses.yaml"));
}

const RobotCommand& RobotPerformer::command(const std::string& label) const {
  const auto it = commands_.find(label);
  if (it != commands_.end()) return it->second;
  std::string known;
  for (const auto& [l, c] : commands_) known += (known.empty() ? "" : " ") + l;
  throw std::invalid_argument("no robot pose for label '" + label + "' in " + poses_source_ +
                              " (known: " + known + ")");
}

HandPose RobotPerformer::pose(const RobotCommand& c, const SubjectParams& subject, Rng* rng) const {
  HandPose p = hand_.pose(c.hand);
  if (!rng) return p;
  // Servo and tendon repeatability: the actuated joint lands a little off; the mimics follow.
  std::array<double, core::kFingerCount> landed = c.hand;
  for (int f = 0; f < core::kFingerCount; ++f) {
    const ActuatedJoint& a = hand_.finger(f);
    const double q = a.angle(c.hand[f]) + rng->normal(0.0, subject.style.repeat_sd_rad);
    landed[f] = std::clamp(a.command(q), 0.0, 1.0);
  }
  return hand_.pose(landed);
}

double RobotPerformer::wristRoll(const RobotCommand& c, const SubjectParams& subject,
                                 Rng* rng) const {
  const double servo = rng ? rng->normal(0.0, subject.style.repeat_sd_rad) : 0.0;
  const actuate::JointRange& l = hand_.wrist().limit;
  return std::clamp(hand_.wristAngle(c.wrist) + servo, l.lower, l.upper) +
         subject.style.wrist_roll_offset_rad;
}

std::string RobotPerformer::describe() const { return hand_.source() + ", " + poses_source_; }

}  // namespace sign_hand::sim
