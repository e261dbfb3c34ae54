// A model of the servo microcontroller's firmware: consumes the PC's bytes, keeps the state the
// board would drive (targets, torque flag), and produces its ACK / NACK replies. Used by the
// emulator tool and by the tests; it is also the executable reference for the firmware author
// (docs/serial_protocol.md, "Board behaviour").
//
// The decoding and the board's decisions are the portable StreamDecoder and BoardCore
// (board_protocol.h), the very code the firmware runs; this class adds the host's conveniences
// (replies as vectors, accepted commands as doubles, fault injection, statistics).
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "sign_hand/actuate/board_protocol.h"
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

class ServoBoard : private BoardIo, private FrameSink {
 public:
  // A board boots with torque off and the joints at rest: fingers open, wrist centred.
  explicit ServoBoard(JointGroup group);

  // Feeds bytes from the PC; returns the reply bytes to send back and appends every accepted
  // command to `accepted` (may be null).
  // `now_ms` is any monotonic millisecond clock (only the link timeout uses it).
  std::vector<std::uint8_t> receive(const std::uint8_t* data, std::size_t size,
                                    std::vector<BoardCommand>* accepted, std::uint32_t now_ms = 0);
  // Link timeout check (BoardCore::tick): without frames for settings().link_timeout_ms the
  // board rests its joints and cuts torque. Never called, the board never times out.
  void tick(std::uint32_t now_ms);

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
  bool enabled() const { return core_.enabled(); }
  std::uint8_t flags() const { return core_.flags(); }
  const BoardSettings& settings() const { return core_.settings(); }
  ServoBoardStats stats() const;

 private:
  // BoardIo
  void send(const std::uint8_t* bytes, std::size_t size) override;
  void saveSettings(const BoardSettings& settings) override { stored_ = settings; }
  // FrameSink (the decoder's events, before the board sees them)
  void onFrame(const FrameView& frame) override;
  void onBadFrame(DecodeError error, std::uint8_t seq, std::uint8_t type) override;
  void syncTargets();

  JointGroup group_;
  BoardCore core_;
  StreamDecoder decoder_;
  BoardSettings stored_;  // the "EEPROM": survives reset()
  std::vector<double> targets_;
  std::vector<std::uint8_t>* reply_ = nullptr;     // during receive()
  std::vector<BoardCommand>* accepted_ = nullptr;  // during receive()
  std::uint32_t now_ms_ = 0;
  int drop_next_ = 0;
  int nack_next_ = 0;
  NackError nack_error_ = NackError::kBadCrc;
  ServoBoardStats stats_;
};

// "seq 12 fingers 0.00 1.00 0.00 0.00 0.00" / "seq 3 wrist 0.50" / "seq 1 enable on".
std::string describeCommand(JointGroup group, const BoardCommand& command);

}  // namespace sign_hand::actuate
