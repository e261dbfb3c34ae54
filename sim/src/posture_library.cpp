#include "sign_hand/sim/posture_library.h"

#include <map>
#include <stdexcept>

namespace sign_hand::sim {
namespace {

using Goal = ThumbTarget::Goal;
constexpr int kIndexF = static_cast<int>(core::FingerType::kIndex);
constexpr int kMiddleF = static_cast<int>(core::FingerType::kMiddle);
constexpr int kRingF = static_cast<int>(core::FingerType::kRing);
constexpr int kPinkyF = static_cast<int>(core::FingerType::kPinky);

// Finger shapes (spread is set per posture).
FingerTarget extended(double spread) { return {spread, 4.0, 6.0}; }
FingerTarget curled() { return {0.0, 80.0, 100.0}; }
FingerTarget halfFlexed() { return {0.0, 42.0, 55.0}; }
FingerTarget curved() { return {0.0, 28.0, 42.0}; }
FingerTarget hooked() { return {0.0, 12.0, 95.0, 65.0}; }
// A finger bent to meet the thumb's tip (6-9, F).
FingerTarget pinching(double spread) { return {spread, 48.0, 52.0}; }

// Thumb shapes.
ThumbTarget thumbAngles(double abd, double flex, double mcp, double ip) {
  ThumbTarget t;
  t.goal = Goal::kAngles;
  t.angles_deg = {abd, flex, mcp, ip};
  return t;
}
ThumbTarget thumbOut() { return thumbAngles(15, -10, 5, 5); }  // 5, 3
ThumbTarget thumbWide() { return thumbAngles(5, -28, 0, 0); }  // L, Y
ThumbTarget thumbReach(int finger, int joint, double along, const core::Vec3& offset,
                       const FingerAngles& start = {40, 40, 30, 30}) {
  ThumbTarget t;
  t.goal = Goal::kReach;
  t.finger = finger;
  t.joint = joint;
  t.along = along;
  t.offset_m = offset;
  t.angles_deg = start;
  return t;
}
// Thumb pad on a fingertip pad: the bone ends stay a pad's thickness apart.
ThumbTarget thumbToTip(int finger) {
  return thumbReach(finger, core::kTip, 0.0, core::Vec3(0, 0, 0.009));
}
// Thumb laid over a curled finger's middle phalanx (1, 2, I, U, X).
ThumbTarget thumbOver(int finger) {
  return thumbReach(finger, core::kPip, 0.5, core::Vec3(0, 0, 0.012), {45, 55, 30, 20});
}
// Thumb folded across the palm toward the ring finger's base (4, B).
ThumbTarget thumbAcrossPalm() {
  return thumbReach(kRingF, core::kMcp, 0.0, core::Vec3(-0.012, 0, 0.016), {35, 60, 30, 20});
}
// Thumb against the radial side of the curled index (A).
ThumbTarget thumbBesideIndex() {
  return thumbReach(kIndexF, core::kPip, 0.0, core::Vec3(-0.004, -0.015, 0.006), {10, 15, 10, 10});
}

PostureSpec make(const std::string& label, const std::string& description, FingerTarget index,
                 FingerTarget middle, FingerTarget ring, FingerTarget pinky, ThumbTarget thumb,
                 double roll_min = 0.0, double roll_max = 0.0) {
  PostureSpec p;
  p.label = label;
  p.description = description;
  p.fingers = {index, middle, ring, pinky};
  p.thumb = thumb;
  p.wrist_roll_min_deg = roll_min;
  p.wrist_roll_max_deg = roll_max;
  return p;
}

const std::map<std::string, PostureSpec>& library() {
  static const std::map<std::string, PostureSpec> kLibrary = [] {
    std::map<std::string, PostureSpec> m;
    auto add = [&m](PostureSpec p) { m[p.label] = std::move(p); };
    add(make("0",
             "all fingers half flexed, thumb touching the middle fingertip (circle); palm 45-90 "
             "deg off the camera",
             halfFlexed(), halfFlexed(), halfFlexed(), halfFlexed(), thumbToTip(kMiddleF), 45, 90));
    add(make("1", "index extended, thumb closed on the middle finger", extended(0), curled(),
             curled(), curled(), thumbOver(kMiddleF)));
    add(make("2", "index and middle extended and spread (V), thumb closed on the ring finger",
             extended(10), extended(-8), curled(), curled(), thumbOver(kRingF)));
    add(make("3", "thumb, index and middle extended, ring and pinky closed", extended(8),
             extended(-6), curled(), curled(), thumbOut()));
    add(make("4", "four fingers extended and spread, thumb across the palm", extended(9),
             extended(0), extended(-7), extended(-16), thumbAcrossPalm()));
    add(make("5", "all fingers extended and spread", extended(9), extended(0), extended(-7),
             extended(-16), thumbOut()));
    add(make("6", "index, middle and ring extended; thumb touches the pinky", extended(8),
             extended(0), extended(-7), pinching(-4), thumbToTip(kPinkyF)));
    add(make("7", "index, middle and pinky extended; thumb touches the ring finger", extended(8),
             extended(0), pinching(-2), extended(-15), thumbToTip(kRingF)));
    add(make("8", "index, ring and pinky extended; thumb touches the middle finger", extended(8),
             pinching(0), extended(-6), extended(-14), thumbToTip(kMiddleF)));
    add(make("9", "middle, ring and pinky extended, a little spread; thumb touches the index",
             pinching(0), extended(0), extended(-4), extended(-9), thumbToTip(kIndexF)));
    add(make("A", "fist, thumb against the side of the index", curled(), curled(), curled(),
             curled(), thumbBesideIndex()));
    add(make("B", "four fingers extended together, thumb across the palm", extended(-1),
             extended(0), extended(1), extended(3), thumbAcrossPalm()));
    add(make("C", "all fingers curved, thumb opposite (C shape); wrist rotated +45 deg", curved(),
             curved(), curved(), curved(), thumbAngles(50, 15, 20, 20), 40, 50));
    // ASL F and 9 share a handshape; signers spread the three free fingers more for F.
    add(make("F", "thumb and index touching, middle, ring and pinky extended and spread",
             pinching(0), extended(-2), extended(-10), extended(-19), thumbToTip(kIndexF)));
    add(make("I", "pinky extended, thumb closed over the middle finger", curled(), curled(),
             curled(), extended(-6), thumbOver(kMiddleF)));
    add(make("L", "thumb and index extended at a right angle", extended(0), curled(), curled(),
             curled(), thumbWide()));
    add(make("U", "index and middle extended together, thumb closed on the ring finger",
             extended(-1), extended(1), curled(), curled(), thumbOver(kRingF)));
    add(make("X", "index hooked, others closed; wrist rotated -45 deg", hooked(), curled(),
             curled(), curled(), thumbOver(kMiddleF), -50, -40));
    add(make("Y", "thumb and pinky extended", curled(), curled(), curled(), extended(-15),
             thumbWide()));
    return m;
  }();
  return kLibrary;
}

std::string joinLabels(const std::vector<std::string>& labels) {
  std::string s;
  for (const auto& l : labels) s += (s.empty() ? "" : " ") + l;
  return s;
}

}  // namespace

const std::vector<std::string>& postureLabels(Mode mode) {
  static const std::vector<std::string> kHri = {"0", "1", "2", "3", "4", "5", "6", "7", "8", "9",
                                                "A", "B", "C", "F", "I", "L", "U", "X", "Y"};
  static const std::vector<std::string> kRri = {"0", "1", "2", "3", "4", "5", "6", "7",
                                                "8", "9", "A", "C", "I", "L", "X", "Y"};
  return mode == Mode::kRri ? kRri : kHri;
}

bool hasPosture(Mode mode, const std::string& label) {
  for (const auto& l : postureLabels(mode))
    if (l == label) return true;
  return false;
}

const PostureSpec& postureSpec(Mode mode, const std::string& label) {
  if (!hasPosture(mode, label))
    throw std::invalid_argument("unknown " + std::string(modeName(mode)) + " posture '" + label +
                                "' (known: " + joinLabels(postureLabels(mode)) + ")");
  return library().at(label);
}

}  // namespace sign_hand::sim
