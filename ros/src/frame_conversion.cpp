#include "sign_hand/ros/frame_conversion.h"

namespace sign_hand {
namespace {

template <typename Array>
core::Vec3 vec(const Array& a, std::size_t offset = 0) {
  return core::Vec3(a[offset], a[offset + 1], a[offset + 2]);
}

template <typename Array>
void put(const core::Vec3& v, Array& a, std::size_t offset = 0) {
  a[offset] = static_cast<float>(v.x());
  a[offset + 1] = static_cast<float>(v.y());
  a[offset + 2] = static_cast<float>(v.z());
}

}  // namespace

void fromMsg(const sign_hand::HandFrame& m, core::HandFrame& f) {
  f.frame_id = m.leap_frame_id;
  f.stamp = m.header.stamp.toSec();
  f.valid = m.valid;
  f.side = m.hand_side <= 2 ? static_cast<core::HandSide>(m.hand_side) : core::HandSide::kUnknown;
  f.hands_in_view = m.hands_in_view;
  f.confidence = m.confidence;
  f.palm_position = vec(m.palm_position);
  f.palm_velocity = vec(m.palm_velocity);
  f.palm_normal = vec(m.palm_normal);
  f.hand_direction = vec(m.hand_direction);
  for (int i = 0; i < core::kFingerCount; ++i) {
    const sign_hand::FingerData& src = m.fingers[i];
    core::Finger& dst = f.fingers[i];
    dst.tip_position = vec(src.tip_position);
    dst.tip_velocity = vec(src.tip_velocity);
    dst.direction = vec(src.direction);
    dst.is_extended = src.is_extended;
    for (int j = 0; j < core::kJointCount; ++j) dst.joints[j] = vec(src.joints, 3 * j);
  }
}

core::HandFrame fromMsg(const sign_hand::HandFrame& m) {
  core::HandFrame f;
  fromMsg(m, f);
  return f;
}

void toMsg(const core::HandFrame& f, const std::string& frame_id, sign_hand::HandFrame& m) {
  m.header.stamp = ros::Time(f.stamp);
  m.header.frame_id = frame_id;
  m.leap_frame_id = f.frame_id;
  m.valid = f.valid;
  m.hand_side = static_cast<std::uint8_t>(f.side);
  m.hands_in_view = static_cast<std::uint8_t>(std::min(f.hands_in_view, 255));
  m.confidence = static_cast<float>(f.confidence);
  put(f.palm_position, m.palm_position);
  put(f.palm_velocity, m.palm_velocity);
  put(f.palm_normal, m.palm_normal);
  put(f.hand_direction, m.hand_direction);
  for (int i = 0; i < core::kFingerCount; ++i) {
    const core::Finger& src = f.fingers[i];
    sign_hand::FingerData& dst = m.fingers[i];
    dst.type = static_cast<std::uint8_t>(i);
    put(src.tip_position, dst.tip_position);
    put(src.tip_velocity, dst.tip_velocity);
    put(src.direction, dst.direction);
    dst.is_extended = src.is_extended;
    for (int j = 0; j < core::kJointCount; ++j) put(src.joints[j], dst.joints, 3 * j);
  }
}

sign_hand::HandFrame toMsg(const core::HandFrame& f, const std::string& frame_id) {
  sign_hand::HandFrame m;
  toMsg(f, frame_id, m);
  return m;
}

}  // namespace sign_hand
