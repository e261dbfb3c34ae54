// The servo protocol's portable heart: constants, CRC, the streaming frame decoder, the board's
// state machine, and the pulse-width mapping with its slew limit (docs/serial_protocol.md).
//
// This one header and board_protocol.cpp are compiled into the AVR firmware (firmware/, with
// avr-gcc, which has no libstdc++) and into the host library, where FrameDecoder, ServoBoard
// and the servo emulator are thin wrappers around them. So the rules here are the firmware's:
// no heap, no exceptions, no STL, fixed buffers, only <stdint.h> / <stddef.h> / <string.h>,
// C++11 (avr-gcc 5.4), and nested namespaces spelled out.
#pragma once

#include <stddef.h>
#include <stdint.h>

namespace sign_hand {
namespace actuate {

constexpr uint8_t kSync0 = 0xA5;
constexpr uint8_t kSync1 = 0x5A;
constexpr size_t kHeaderSize = 5;  // sync, sync, seq, type, length
constexpr size_t kCrcSize = 2;
constexpr size_t kMaxPayload = 32;
constexpr size_t kMaxFrameSize = kHeaderSize + kMaxPayload + kCrcSize;
constexpr uint16_t kWireFullScale = 10000;
constexpr int kHandJointCount = 5;   // thumb, index, middle, ring, pinky
constexpr int kWristJointCount = 1;  // roll about the forearm axis
constexpr int kMaxChannels = kHandJointCount;

enum class MessageType : uint8_t {
  // PC -> board
  kSetFingers = 0x01,      // payload: 5 x uint16 targets, thumb..pinky
  kSetWrist = 0x02,        // payload: 1 x uint16 target
  kEnable = 0x03,          // payload: uint8 0 = torque off, 1 = torque on
  kPing = 0x04,            // payload: none; a heartbeat the board must acknowledge
  kSetCalibration = 0x05,  // payload: channel, min us, max us, flags, slew us/s (8 bytes)
  kSetLinkTimeout = 0x06,  // payload: uint16 ms without a frame before the safe pose; 0 = never
  kGetStatus = 0x07,       // payload: none; answered by kStatus instead of kAck
  // board -> PC
  kAck = 0x81,     // payload: uint8 acknowledged seq, uint8 BoardFlags
  kNack = 0x82,    // payload: uint8 rejected seq, uint8 NackError
  kStatus = 0x83,  // payload: see StatusReport
};

// Bits of the ACK's status byte: the board's state after applying the frame. Bit 0 is the only
// one older PCs read; the others explain why torque is off.
enum BoardFlags : uint8_t {
  kFlagEnabled = 0x01,        // torque on
  kFlagLinkLost = 0x02,       // the link timeout moved the joints to rest and cut torque
  kFlagWatchdogReset = 0x04,  // the last reset was the watchdog's (firmware hung)
};

enum class NackError : uint8_t {
  kBadCrc = 0x01,       // CRC mismatch (the seq echoed may itself be corrupt)
  kBadLength = 0x02,    // length byte over kMaxPayload, or wrong for the type
  kUnknownType = 0x03,  // type this board does not implement (e.g. set_wrist to the hand board)
  kDisabled = 0x04,     // a set command while torque is off; the target is not stored
  kBadValue = 0x05,     // a value out of range (target, enable byte, calibration)
};

// Which actuator a node / board drives; decides the set message and the number of targets.
enum class JointGroup : uint8_t { kHand, kWrist };
inline int jointCount(JointGroup group) {
  return group == JointGroup::kHand ? kHandJointCount : kWristJointCount;
}
inline MessageType setMessageType(JointGroup group) {
  return group == JointGroup::kHand ? MessageType::kSetFingers : MessageType::kSetWrist;
}
// Rest (boot and safe) position of a joint in wire units: fingers open, wrist centred.
inline uint16_t restWire(JointGroup group) {
  return group == JointGroup::kHand ? kWireFullScale : kWireFullScale / 2;
}

// Payload bytes a PC -> board type must carry, or -1 for types no board accepts.
int expectedPayloadSize(uint8_t type);

// CRC-16/CCITT-FALSE (see crc16.h).
constexpr uint16_t kCrc16Init = 0xFFFF;
uint16_t crc16CcittUpdate(uint16_t crc, const uint8_t* data, size_t size);
inline uint16_t crc16Ccitt(const uint8_t* data, size_t size) {
  return crc16CcittUpdate(kCrc16Init, data, size);
}

// Writes a whole frame into out (capacity >= kHeaderSize + length + kCrcSize); returns its size,
// or 0 when length > kMaxPayload.
size_t encodeFrameInto(uint8_t seq, uint8_t type, const uint8_t* payload, size_t length,
                       uint8_t* out);

inline uint16_t readU16(const uint8_t* p) { return static_cast<uint16_t>(p[0] | (p[1] << 8)); }
inline void writeU16(uint8_t* p, uint16_t v) {
  p[0] = static_cast<uint8_t>(v & 0xFF);
  p[1] = static_cast<uint8_t>(v >> 8);
}

// ---------------------------------------------------------------------------------------------
// Decoding

// A decoded frame; payload points into the decoder's buffer and is valid only during the call.
struct FrameView {
  uint8_t seq;
  uint8_t type;
  uint8_t length;
  const uint8_t* payload;
};

enum class DecodeError : uint8_t { kBadCrc, kBadLength };

class FrameSink {
 public:
  virtual void onFrame(const FrameView& frame) = 0;
  // A failed candidate: seq and type as received (untrustworthy, echoed in the NACK).
  virtual void onBadFrame(DecodeError error, uint8_t seq, uint8_t type) = 0;

 protected:
  ~FrameSink() = default;
};

struct StreamStats {
  uint32_t frames = 0;         // good frames
  uint32_t bad_crc = 0;        // candidates rejected by the CRC
  uint32_t bad_length = 0;     // candidates with a length byte over kMaxPayload
  uint32_t garbage_bytes = 0;  // bytes discarded while hunting for a sync pair
};

// Byte-at-a-time decoder with one frame of buffer. Resynchronisation as specified: hunt for
// A5 5A (a trailing lone A5 is kept), and when a candidate fails (length over kMaxPayload, or
// CRC) drop only its first byte and rescan, so a real frame inside the bad one is still found.
class StreamDecoder {
 public:
  void feed(uint8_t byte, FrameSink& sink);
  void reset() { size_ = 0; }
  size_t buffered() const { return size_; }
  const StreamStats& stats() const { return stats_; }

 private:
  void drop(size_t count);

  uint8_t buf_[kMaxFrameSize] = {};
  uint8_t size_ = 0;
  StreamStats stats_;
};

// ---------------------------------------------------------------------------------------------
// Calibration and pulses

constexpr uint16_t kMinPulseUs = 500;  // widest range any hobby servo accepts
constexpr uint16_t kMaxPulseUs = 2500;
constexpr uint16_t kFramePeriodUs = 20000;  // 50 Hz
constexpr uint8_t kCalInverted = 0x01;
constexpr size_t kCalibrationPayload = 8;

// One servo channel: wire 0 maps to min_us, 10000 to max_us (swapped when inverted, for a
// servo mounted the other way round). slew_us_per_s bounds how fast the pulse moves (0: no
// limit); the default crosses the 1000 us range in 0.5 s, gentle enough for a tendon.
struct ChannelCalibration {
  uint16_t min_us = 1000;
  uint16_t max_us = 2000;
  uint8_t flags = 0;
  uint16_t slew_us_per_s = 2000;
};

struct BoardSettings {
  ChannelCalibration channels[kMaxChannels];
  uint16_t link_timeout_ms = 3000;  // > 2 x the PC's 1 s heartbeat
};

// True when the calibration can be applied (kMinPulseUs <= min < max <= kMaxPulseUs, known flags).
bool validCalibration(const ChannelCalibration& cal);
// Parses / builds the kSetCalibration payload: channel, min_us, max_us, flags, slew_us_per_s.
bool parseCalibration(const uint8_t* payload, uint8_t length, uint8_t& channel,
                      ChannelCalibration& cal);
void writeCalibration(uint8_t channel, const ChannelCalibration& cal, uint8_t* payload);

// Pulse width for a wire target, in timer ticks (ticks_per_us ticks per microsecond), rounded.
uint16_t pulseTicks(const ChannelCalibration& cal, uint16_t wire, uint8_t ticks_per_us);

// The pulses actually driven: each 20 ms frame every channel moves towards its target by at most
// its slew step. Pure arithmetic; the firmware calls step() once per servo frame.
class ServoOutput {
 public:
  ServoOutput(uint8_t channels, uint8_t ticks_per_us) : channels_(channels), tpu_(ticks_per_us) {}
  // Starts every channel at its target (after boot the true servo position is unknown).
  void jumpTo(const BoardSettings& settings, const uint16_t* wire);
  // One frame; returns true when every channel is at its target.
  bool step(const BoardSettings& settings, const uint16_t* wire);
  uint16_t ticks(uint8_t channel) const { return ticks_[channel]; }
  uint8_t channels() const { return channels_; }

 private:
  uint8_t channels_;
  uint8_t tpu_;
  uint16_t ticks_[kMaxChannels] = {};
};

// ---------------------------------------------------------------------------------------------
// The board

// Where the board's bytes and settings go: the UART and EEPROM on the firmware, a vector and
// memory on the host.
class BoardIo {
 public:
  virtual void send(const uint8_t* bytes, size_t size) = 0;
  virtual void saveSettings(const BoardSettings& settings) = 0;

 protected:
  ~BoardIo() = default;
};

// What the board did with one frame.
struct FrameOutcome {
  bool accepted = false;  // ACKed (or answered with a status)
  NackError error = NackError::kBadCrc;
};

// kStatus payload.
struct StatusReport {
  uint8_t seq = 0;    // the get_status frame answered
  uint8_t flags = 0;  // BoardFlags
  uint8_t reset_cause =
      0;  // the AVR's MCUSR at boot: 1 power-on, 2 external, 4 brown-out, 8 watchdog
  uint16_t link_timeout_ms = 0;
  uint16_t frames = 0;  // good frames received (wraps)
  uint16_t bad_crc = 0;
  uint16_t bad_length = 0;
  uint16_t garbage_bytes = 0;
  uint16_t rx_overruns = 0;  // bytes the firmware's receive buffer had to drop
  uint8_t channels = 0;
  uint16_t pulse_qus[kMaxChannels] = {};  // current pulse, 0.25 us units; 0 = not driven
};
constexpr size_t kStatusFixedSize = 16;
size_t writeStatus(const StatusReport& status, uint8_t* payload);  // returns the length
bool parseStatus(const uint8_t* payload, uint8_t length, StatusReport& status);

// The board's protocol state machine (docs/serial_protocol.md, "Board behaviour"): answers
// every frame with one ACK / NACK / status, keeps the targets and the torque state, stores
// calibration, and on link loss moves to rest and cuts torque. Times are milliseconds of any
// monotonic clock (wrapping uint32 arithmetic).
class BoardCore : public FrameSink {
 public:
  BoardCore(JointGroup group, BoardIo& io);

  // Power-on state (torque off, joints at rest) with the given stored settings.
  void reset(const BoardSettings& settings, uint8_t reset_cause);
  // Decodes one byte; answers every frame it completes.
  void receive(uint8_t byte, uint32_t now_ms);
  // Checks the link timeout; call often (every servo frame).
  void tick(uint32_t now_ms);
  // The output reached rest after a link loss: torque can go off now.
  void restReached() { safing_ = false; }

  // Frame handling, also used by hosts that inject faults between decoder and board.
  FrameOutcome handleFrame(const FrameView& frame, uint32_t now_ms);
  void handleBadFrame(DecodeError error, uint8_t seq);
  void nack(uint8_t seq, NackError error);

  JointGroup group() const { return group_; }
  uint8_t channels() const { return static_cast<uint8_t>(jointCount(group_)); }
  const uint16_t* targets() const { return targets_; }
  bool enabled() const { return enabled_; }
  // Pulses are driven while torque is on, and after a link loss until rest is reached.
  bool driving() const { return enabled_ || safing_; }
  bool safing() const { return safing_; }
  uint8_t flags() const;
  const BoardSettings& settings() const { return settings_; }
  const StreamStats& rxStats() const { return decoder_.stats(); }
  // Filled by the firmware into status replies.
  uint16_t rx_overruns = 0;
  uint16_t pulse_qus[kMaxChannels] = {};

  // FrameSink
  void onFrame(const FrameView& frame) override;
  void onBadFrame(DecodeError error, uint8_t seq, uint8_t type) override;

 private:
  void reply(uint8_t type, const uint8_t* payload, size_t length);
  void ack(uint8_t seq);

  JointGroup group_;
  BoardIo& io_;
  StreamDecoder decoder_;
  BoardSettings settings_;
  uint16_t targets_[kMaxChannels] = {};
  bool enabled_ = false;
  bool safing_ = false;
  bool link_lost_ = false;
  uint8_t reset_cause_ = 0;
  uint8_t tx_seq_ = 0;
  uint32_t now_ms_ = 0;
  uint32_t last_rx_ms_ = 0;
};

}  // namespace actuate
}  // namespace sign_hand
