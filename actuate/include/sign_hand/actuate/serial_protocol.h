// The PC <-> servo-board wire protocol (docs/serial_protocol.md is the specification; this
// header is its C++ mirror, so keep the two in step).
//
//   offset  size  field
//   0       1     sync 0xA5
//   1       1     sync 0x5A
//   2       1     seq      sender's sequence number (wraps at 256)
//   3       1     type     MessageType
//   4       1     length   payload bytes, 0..kMaxPayload
//   5       n     payload  little-endian fields
//   5+n     2     crc      CRC-16/CCITT-FALSE over seq..payload, big-endian (high byte first)
//
// Positions travel as uint16 0..kWireFullScale (0.01 % steps): integers keep float formatting
// out of the microcontroller and 10000 reads well in a hex dump (0x2710).
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace sign_hand::actuate {

constexpr std::uint8_t kSync0 = 0xA5;
constexpr std::uint8_t kSync1 = 0x5A;
constexpr std::size_t kHeaderSize = 5;  // sync, sync, seq, type, length
constexpr std::size_t kCrcSize = 2;
constexpr std::size_t kMaxPayload = 32;
constexpr std::size_t kMaxFrameSize = kHeaderSize + kMaxPayload + kCrcSize;
constexpr std::uint16_t kWireFullScale = 10000;
constexpr int kHandJointCount = 5;   // thumb, index, middle, ring, pinky
constexpr int kWristJointCount = 1;  // roll about the forearm axis

enum class MessageType : std::uint8_t {
  // PC -> board
  kSetFingers = 0x01,  // payload: 5 x uint16 targets, thumb..pinky
  kSetWrist = 0x02,    // payload: 1 x uint16 target
  kEnable = 0x03,      // payload: uint8 0 = torque off, 1 = torque on
  kPing = 0x04,        // payload: none; a heartbeat the board must acknowledge
  // board -> PC
  kAck = 0x81,   // payload: uint8 acknowledged seq, uint8 BoardFlags
  kNack = 0x82,  // payload: uint8 rejected seq, uint8 NackError
};
const char* messageTypeName(std::uint8_t type);  // "set_fingers", ..., "unknown"

// Bits of the ACK's status byte: the board's state after applying the frame.
enum BoardFlags : std::uint8_t { kFlagEnabled = 0x01 };

enum class NackError : std::uint8_t {
  kBadCrc = 0x01,       // CRC mismatch (the seq echoed may itself be corrupt)
  kBadLength = 0x02,    // length byte over kMaxPayload, or wrong for the type
  kUnknownType = 0x03,  // type this board does not implement (e.g. set_wrist to the hand board)
  kDisabled = 0x04,     // a set command while torque is off; the target is not stored
  kBadValue = 0x05,     // a target above kWireFullScale or an enable byte other than 0/1
};
const char* nackErrorName(std::uint8_t code);

// Which actuator a node / board drives; decides the set message and the number of targets.
enum class JointGroup : std::uint8_t { kHand, kWrist };
const char* jointGroupName(JointGroup group);  // "hand" / "wrist"
int jointCount(JointGroup group);
MessageType setMessageType(JointGroup group);

struct Frame {
  std::uint8_t seq = 0;
  std::uint8_t type = 0;  // a MessageType value; kept raw so unknown types survive decoding
  std::vector<std::uint8_t> payload;
};

// Serialises a frame (payload must be at most kMaxPayload bytes; longer throws
// std::length_error, since that is a programming error, not a wire condition).
std::vector<std::uint8_t> encodeFrame(const Frame& frame);

// [0,1] position <-> wire value. Out-of-range and NaN inputs clamp (NaN -> 0: closed/-45 deg is
// the position a half-assembled hand tolerates best).
std::uint16_t toWire(double position);
double fromWire(std::uint16_t value);

// Builders for PC -> board frames.
Frame makeSetTargets(std::uint8_t seq, JointGroup group, const std::vector<double>& targets);
Frame makeEnable(std::uint8_t seq, bool enabled);
Frame makePing(std::uint8_t seq);
// Builders for board -> PC frames.
Frame makeAck(std::uint8_t seq, std::uint8_t acked_seq, std::uint8_t flags);
Frame makeNack(std::uint8_t seq, std::uint8_t rejected_seq, NackError error);

// Payload readers. Each returns false (and leaves the output alone) when the payload has the
// wrong size for its type, so callers can answer kBadLength.
bool parseTargets(const Frame& frame, std::vector<std::uint16_t>& wire_targets);
bool parseEnable(const Frame& frame, std::uint8_t& value);
struct Reply {
  bool ack = false;         // true: ACK, false: NACK
  std::uint8_t seq = 0;     // the seq being answered
  std::uint8_t status = 0;  // BoardFlags for an ACK, NackError for a NACK
};
bool parseReply(const Frame& frame, Reply& reply);

// Number of payload bytes a PC -> board type must carry, or -1 for types the board does not
// accept.
int expectedPayloadSize(std::uint8_t type);

// "A5 5A 07 01 ..." for logs and docs.
std::string toHex(const std::vector<std::uint8_t>& bytes);

}  // namespace sign_hand::actuate
