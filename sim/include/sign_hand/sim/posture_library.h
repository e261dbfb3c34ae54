// The static postures of thesis 4.1 as joint targets for the simulated hand.
//
// HRI (a human signs): digits 0-9 and letters A B C F I L U X Y.
// RRI (the robot hand signs): digits 0-9 and letters A C I L X Y.
// Targets are a typical adult's; PostureSolver turns them into one subject's joint angles.
#pragma once

#include <array>
#include <limits>
#include <string>
#include <vector>

#include "sign_hand/frame.h"
#include "sign_hand/sim/hand_model.h"
#include "sign_hand/sim/subject.h"

namespace sign_hand::sim {

// One long finger's target, degrees (signs as in hand_model.h: + spread toward the thumb,
// + flexion toward the palm). dip_deg NaN: DIP follows PIP by the subject's dip_ratio.
struct FingerTarget {
  double spread_deg = 0.0;
  double mcp_deg = 0.0;
  double pip_deg = 0.0;
  double dip_deg = std::numeric_limits<double>::quiet_NaN();
};

// The thumb either takes fixed angles or reaches for a point on a finger (thumb-to-fingertip
// circles, thumb resting on curled fingers or across the palm), solved per subject.
struct ThumbTarget {
  enum class Goal { kAngles, kReach };
  Goal goal = Goal::kAngles;
  FingerAngles angles_deg{};                 // kAngles: the angles; kReach: where the solver starts
  int finger = 0;                            // kReach: which finger (FingerType)
  int joint = core::kTip;                    // kReach: which joint of it (FingerJoint) ...
  double along = 0.0;                        // ... and how far toward the next joint, 0..1
  core::Vec3 offset_m = core::Vec3::Zero();  // kReach: palm-frame offset at the reference hand size
};

struct PostureSpec {
  std::string label;
  std::string description;
  std::array<FingerTarget, 4> fingers{};  // index, middle, ring, pinky
  ThumbTarget thumb;
  // Forearm rotation about the hand direction, degrees, drawn uniformly per recording
  // (digit 0: 45-90, C: +45, X: -45; the rest face the camera).
  double wrist_roll_min_deg = 0.0;
  double wrist_roll_max_deg = 0.0;
};

// The labels of a mode, in the thesis' order (digits, then letters).
const std::vector<std::string>& postureLabels(Mode mode);
bool hasPosture(Mode mode, const std::string& label);
// Throws std::invalid_argument naming the mode's labels if the label is not one of them.
const PostureSpec& postureSpec(Mode mode, const std::string& label);

}  // namespace sign_hand::sim
