#include "sign_hand/actuate/serial_protocol.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>

namespace sign_hand::actuate {
namespace {

void putU16(std::vector<std::uint8_t>& out, std::uint16_t v) {
  out.push_back(static_cast<std::uint8_t>(v & 0xFF));
  out.push_back(static_cast<std::uint8_t>(v >> 8));
}

}  // namespace

const char* messageTypeName(std::uint8_t type) {
  switch (static_cast<MessageType>(type)) {
    case MessageType::kSetFingers:
      return "set_fingers";
    case MessageType::kSetWrist:
      return "set_wrist";
    case MessageType::kEnable:
      return "enable";
    case MessageType::kPing:
      return "ping";
    case MessageType::kSetCalibration:
      return "set_calibration";
    case MessageType::kSetLinkTimeout:
      return "set_link_timeout";
    case MessageType::kGetStatus:
      return "get_status";
    case MessageType::kAck:
      return "ack";
    case MessageType::kNack:
      return "nack";
    case MessageType::kStatus:
      return "status";
  }
  return "unknown";
}

const char* nackErrorName(std::uint8_t code) {
  switch (static_cast<NackError>(code)) {
    case NackError::kBadCrc:
      return "bad_crc";
    case NackError::kBadLength:
      return "bad_length";
    case NackError::kUnknownType:
      return "unknown_type";
    case NackError::kDisabled:
      return "disabled";
    case NackError::kBadValue:
      return "bad_value";
  }
  return "unknown_error";
}

const char* jointGroupName(JointGroup group) {
  return group == JointGroup::kHand ? "hand" : "wrist";
}

std::vector<std::uint8_t> encodeFrame(const Frame& frame) {
  if (frame.payload.size() > kMaxPayload)
    throw std::length_error("servo frame payload of " + std::to_string(frame.payload.size()) +
                            " bytes exceeds " + std::to_string(kMaxPayload));
  std::vector<std::uint8_t> out(kHeaderSize + frame.payload.size() + kCrcSize);
  encodeFrameInto(frame.seq, frame.type, frame.payload.data(), frame.payload.size(), out.data());
  return out;
}

std::uint16_t toWire(double position) {
  if (!(position > 0.0)) return 0;  // also NaN
  if (position >= 1.0) return kWireFullScale;
  return static_cast<std::uint16_t>(std::lround(position * kWireFullScale));
}

double fromWire(std::uint16_t value) {
  return static_cast<double>(std::min<std::uint16_t>(value, kWireFullScale)) / kWireFullScale;
}

Frame makeSetTargets(std::uint8_t seq, JointGroup group, const std::vector<double>& targets) {
  Frame f;
  f.seq = seq;
  f.type = static_cast<std::uint8_t>(setMessageType(group));
  for (double t : targets) putU16(f.payload, toWire(t));
  return f;
}

Frame makeEnable(std::uint8_t seq, bool enabled) {
  return Frame{seq,
               static_cast<std::uint8_t>(MessageType::kEnable),
               {static_cast<std::uint8_t>(enabled ? 1 : 0)}};
}

Frame makePing(std::uint8_t seq) {
  return Frame{seq, static_cast<std::uint8_t>(MessageType::kPing), {}};
}

Frame makeAck(std::uint8_t seq, std::uint8_t acked_seq, std::uint8_t flags) {
  return Frame{seq, static_cast<std::uint8_t>(MessageType::kAck), {acked_seq, flags}};
}

Frame makeNack(std::uint8_t seq, std::uint8_t rejected_seq, NackError error) {
  return Frame{seq,
               static_cast<std::uint8_t>(MessageType::kNack),
               {rejected_seq, static_cast<std::uint8_t>(error)}};
}

Frame makeSetCalibration(std::uint8_t seq, std::uint8_t channel, const ChannelCalibration& cal) {
  Frame f{seq, static_cast<std::uint8_t>(MessageType::kSetCalibration),
          std::vector<std::uint8_t>(kCalibrationPayload)};
  writeCalibration(channel, cal, f.payload.data());
  return f;
}

Frame makeSetLinkTimeout(std::uint8_t seq, std::uint16_t timeout_ms) {
  Frame f{seq, static_cast<std::uint8_t>(MessageType::kSetLinkTimeout), {0, 0}};
  writeU16(f.payload.data(), timeout_ms);
  return f;
}

Frame makeGetStatus(std::uint8_t seq) {
  return Frame{seq, static_cast<std::uint8_t>(MessageType::kGetStatus), {}};
}

bool parseStatus(const Frame& frame, StatusReport& status) {
  if (static_cast<MessageType>(frame.type) != MessageType::kStatus ||
      frame.payload.size() > kMaxPayload)
    return false;
  return parseStatus(frame.payload.data(), static_cast<std::uint8_t>(frame.payload.size()), status);
}

bool parseTargets(const Frame& frame, std::vector<std::uint16_t>& wire_targets) {
  const int expected = expectedPayloadSize(frame.type);
  const auto type = static_cast<MessageType>(frame.type);
  if ((type != MessageType::kSetFingers && type != MessageType::kSetWrist) ||
      static_cast<int>(frame.payload.size()) != expected)
    return false;
  wire_targets.clear();
  for (std::size_t i = 0; i + 1 < frame.payload.size(); i += 2)
    wire_targets.push_back(
        static_cast<std::uint16_t>(frame.payload[i] | (frame.payload[i + 1] << 8)));
  return true;
}

bool parseEnable(const Frame& frame, std::uint8_t& value) {
  if (static_cast<MessageType>(frame.type) != MessageType::kEnable || frame.payload.size() != 1)
    return false;
  value = frame.payload[0];
  return true;
}

bool parseReply(const Frame& frame, Reply& reply) {
  const auto type = static_cast<MessageType>(frame.type);
  if ((type != MessageType::kAck && type != MessageType::kNack) || frame.payload.size() != 2)
    return false;
  reply.ack = type == MessageType::kAck;
  reply.seq = frame.payload[0];
  reply.status = frame.payload[1];
  return true;
}

std::string toHex(const std::vector<std::uint8_t>& bytes) {
  std::string out;
  char buf[4];
  for (std::size_t i = 0; i < bytes.size(); ++i) {
    std::snprintf(buf, sizeof(buf), i ? " %02X" : "%02X", bytes[i]);
    out += buf;
  }
  return out;
}

}  // namespace sign_hand::actuate
