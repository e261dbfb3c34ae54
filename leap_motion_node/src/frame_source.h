// The frame-source seam of leap_motion_node: one interface, three implementations
// (LeapC device, replay of a recording, live simulator), chosen by the ~source parameter.
// Like the velodyne driver's input.cc, the node above it never knows which one it has.
#pragma once

#include <memory>
#include <optional>
#include <string>

#include "sign_hand/GroundTruth.h"
#include "sign_hand/frame.h"

namespace sign_hand {

// One event from a source: a frame, optionally preceded by the ground-truth span that starts
// with it (recordings and the simulator know what the hand is doing; a device does not).
struct SourceEvent {
  core::HandFrame frame;                        // stamp in the source's own time base, s
  std::optional<sign_hand::GroundTruth> truth;  // frame ids in the source's numbering
};

class FrameSource {
 public:
  virtual ~FrameSource() = default;
  virtual std::string describe() const = 0;
  // Waits up to timeout_s for the next event. nullopt: nothing yet (device idle, timeout) or,
  // if finished() is true, the end of the recording.
  virtual std::optional<SourceEvent> next(double timeout_s) = 0;
  // A recording that has been played to its end; a device or simulator never finishes.
  virtual bool finished() const { return false; }
  // Whether stamps are the source's own clock (recordings, simulator: the node paces and
  // re-stamps them) or already ROS time (a live device: its tracking time mapped to ROS time).
  virtual bool needsPacing() const = 0;
  // A live device's state in one word ("no_service", "no_device", "tracking"), published on
  // ~status when it changes; "" for sources that have none (recordings, simulator).
  virtual std::string status() const { return ""; }
  // Starts the recording again from the beginning (loop mode); false if unsupported.
  virtual bool rewind() { return false; }
};

}  // namespace sign_hand
