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

#include "sign_hand/actuate/board_protocol.h"

namespace sign_hand::actuate {

// Constants, message types, flags, NACK codes, JointGroup, jointCount(), setMessageType() and
// expectedPayloadSize() are the portable code's (board_protocol.h), shared with the firmware.
const char* messageTypeName(std::uint8_t type);  // "set_fingers", ..., "unknown"
const char* nackErrorName(std::uint8_t code);
const char* jointGroupName(JointGroup group);  // "hand" / "wrist"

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
// Calibration of one channel, stored by the board in EEPROM (survives a reset).
Frame makeSetCalibration(std::uint8_t seq, std::uint8_t channel, const ChannelCalibration& cal);
// Link timeout in ms (0: never), stored in EEPROM.
Frame makeSetLinkTimeout(std::uint8_t seq, std::uint16_t timeout_ms);
Frame makeGetStatus(std::uint8_t seq);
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

bool parseStatus(const Frame& frame, StatusReport& status);  // a kStatus frame

// "A5 5A 07 01 ..." for logs and docs.
std::string toHex(const std::vector<std::uint8_t>& bytes);

}  // namespace sign_hand::actuate
