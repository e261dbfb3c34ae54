// A model of the servo microcontroller's firmware: consumes the PC's bytes, keeps the state the
// board would drive (targets, torque flag), and produces its ACK / NACK replies. Used by the
// emulator tool and by the tests; it is also the executable reference for the firmware author
// (docs/serial_protocol.md, "Board behaviour").
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "sign_hand/actuate/frame_decoder.h"
#include "sign_hand/actuate/serial_protocol.h"

namespace sign_hand::actuate {

// One frame the board accepted (ACKed).
struct BoardCommand {
  std::uint8_t seq = 0;
  MessageType type = MessageType::kPing;
  std::vector<double> targets;  // set frames: the new targets, [0,1]; otherwise the held ones
  bool enabled = false;         // torque flag after the frame
};

struct ServoBoardStats {
  std::size_t accepted = 0;  // frames ACKed
  std::size_t nacked = 0;    // frames NACKed, any reason
  std::size_t bad_crc = 0;
  std::size_t bad_length = 0;
  std::size_t unknown_type = 0;
  std::size_t disabled = 0;  // set frames refused while torque was off
  std::size_t bad_value = 0;
  std::size_t dropped = 0;   // frames ignored on purpose (dropNextFrames)
  std::size_t injected = 0;  // frames NACKed on purpose (nackNextFrames)
  std::size_t garbage_bytes = 0;
};

class ServoBoard {
 public:
  // A board boots with torque off and the joints at rest: fingers open, wrist centred.
  explicit ServoBoard(JointGroup group);

  // Feeds bytes from the PC; returns the reply bytes to send back and appends every accepted
  // command to `accepted` (may be null).
  std::vector<std::uint8_t> receive(const std::uint8_t* data, std::size_t size,
                                    std::vector<BoardCommand>* accepted);

  // Fault injection: the next `count` well-formed frames are swallowed without a reply, as if
  // lost on the wire (exercises the PC's ACK timeout and retransmission).
  void dropNextFrames(int count) { drop_next_ = count; }
  // Fault injection: the next `count` well-formed frames are refused with `error`, as if the
  // board had seen them damaged (kBadCrc) or could not apply them.
  void nackNextFrames(int count, NackError error) {
    nack_next_ = count;
    nack_error_ = error;
  }
  // Power cycle: torque off, joints at rest, partial input forgotten.
  void reset();

  JointGroup group() const { return group_; }
  const std::vector<double>& targets() const { return targets_; }
  bool enabled() const { return enabled_; }
  ServoBoardStats stats() const;

 private:
  void handleFrame(const Frame& frame, std::vector<std::uint8_t>& reply,
                   std::vector<BoardCommand>* accepted);
  void nack(const Frame& frame, NackError error, std::vector<std::uint8_t>& reply);

  JointGroup group_;
  FrameDecoder decoder_;
  std::vector<double> targets_;
  bool enabled_ = false;
  std::uint8_t tx_seq_ = 0;
  int drop_next_ = 0;
  int nack_next_ = 0;
  NackError nack_error_ = NackError::kBadCrc;
  ServoBoardStats stats_;
};

// "seq 12 fingers 0.00 1.00 0.00 0.00 0.00" / "seq 3 wrist 0.50" / "seq 1 enable on".
std::string describeCommand(JointGroup group, const BoardCommand& command);

}  // namespace sign_hand::actuate
