// The ten dynamic gestures of thesis 5.1 as timed keyframes for the simulated hand.
//
// Non-rotation gestures change the handshape and come back (grab 5 -> A -> 5, click: the index
// bends a little, one 5 -> 1 -> 5, four 5 -> 4 -> 5, come: the four fingers close with the
// thumb held out); rotation gestures hold one handshape while the forearm rolls 0 -> -45 -> +45 ->
// 0 deg (no: 5, good: Y, ok: 9, L: L, love: ILY). A keyframe names a handshape and a roll at a
// fraction of the gesture's duration; GesturePerformance (gesture_performance.h) turns them
// into one subject's motion.
#pragma once

#include <string>
#include <vector>

#include "sign_hand/sim/posture_library.h"

namespace sign_hand::sim {

struct GestureKeyframe {
  double at = 0.0;        // fraction of the gesture's duration, 0..1, increasing
  std::string shape;      // a handshape name (gestureHandshape)
  double roll_deg = 0.0;  // forearm rotation, the convention of placement.h
};

struct GestureSpec {
  std::string name;
  std::string description;
  bool rotation = false;              // the wrist rolls; the handshape stays
  std::vector<GestureKeyframe> keys;  // first at 0, last at 1
};

// The ten gestures in the thesis' order: grab click one four come no good ok L love.
const std::vector<std::string>& gestureNames();
bool isGesture(const std::string& name);
// Throws std::invalid_argument naming the known gestures.
const GestureSpec& gestureSpec(const std::string& name);

// The handshapes the keyframes use: HRI postures 5 A 1 4 Y 9 L, plus "click" (5 with the index
// a little bent), "open_thumb_out" / "fist_thumb_out" (four fingers open / closed, the thumb held
// out to the side: come) and "ILY" (thumb, index and pinky extended). Throws std::invalid_argument
// for an unknown name.
const PostureSpec& gestureHandshape(const std::string& shape);

}  // namespace sign_hand::sim
