// The hand-tracking frame model every stage of the pipeline works on.
//
// Units are SI throughout the core (metres, metres per second, seconds, unit vectors) in the
// Leap device frame: right-handed, origin at the centre of the device's top, +y up, +z toward
// the user. The Leap SDK's millimetres are converted once, by the frame source.
#pragma once

#include <array>
#include <cstdint>
#include <string>

#include <Eigen/Core>

namespace sign_hand::core {

using Vec3 = Eigen::Vector3d;

enum class FingerType : std::uint8_t { kThumb = 0, kIndex = 1, kMiddle = 2, kRing = 3, kPinky = 4 };
constexpr int kFingerCount = 5;
const char* fingerName(int finger);  // "thumb", "index", ...

enum class HandSide : std::uint8_t { kUnknown = 0, kLeft = 1, kRight = 2 };
const char* handSideName(HandSide side);

// Joints of one finger from the wrist outwards, as the Leap SDK's four bones give them.
enum FingerJoint : int { kCarpal = 0, kMcp = 1, kPip = 2, kDip = 3, kTip = 4 };
constexpr int kJointCount = 5;

struct Finger {
  Vec3 tip_position = Vec3::Zero();  // m
  Vec3 tip_velocity = Vec3::Zero();  // m/s
  Vec3 direction = Vec3::Zero();     // unit, distal phalanx DIP -> tip
  bool is_extended = false;
  // m; the thumb's carpal and MCP coincide. Spelled out: Eigen's default constructor leaves a
  // vector uninitialised, and a "missing finger" must read as all zeros.
  std::array<Vec3, kJointCount> joints{Vec3::Zero(), Vec3::Zero(), Vec3::Zero(), Vec3::Zero(),
                                       Vec3::Zero()};
};

struct HandFrame {
  std::int64_t frame_id = 0;  // the device's frame counter
  double stamp = 0.0;         // s, acquisition time
  bool valid = false;         // a usable hand is in the frame
  HandSide side = HandSide::kUnknown;
  int hands_in_view = 0;
  double confidence = 0.0;  // 0..1

  Vec3 palm_position = Vec3::Zero();   // m
  Vec3 palm_velocity = Vec3::Zero();   // m/s
  Vec3 palm_normal = Vec3::Zero();     // unit
  Vec3 hand_direction = Vec3::Zero();  // unit, palm -> fingers
  std::array<Finger, kFingerCount> fingers{};

  const Finger& finger(FingerType f) const { return fingers[static_cast<int>(f)]; }
  Finger& finger(FingerType f) { return fingers[static_cast<int>(f)]; }
};

// A frame together with what it shows; the unit of the data files (datasets/README.md).
struct LabelledFrame {
  HandFrame frame;
  std::string subject;   // who signed it ("s03", "robotA"); leave-subjects-out splits use it
  std::string label;     // posture / gesture class name; "" for unlabelled
  std::string position;  // where the hand was (thesis 4.1.2: up, down, left, right, centre)
  int sample = 0;        // sample index within (subject, label, position); a dynamic
                         // sample's frames share one index
};

}  // namespace sign_hand::core
