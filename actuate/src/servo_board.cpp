#include "sign_hand/actuate/servo_board.h"

#include <cstdio>

namespace sign_hand::actuate {
namespace {

std::vector<double> restPosition(JointGroup group) {
  // Fingers open (tendons slack), wrist at 0 deg.
  return std::vector<double>(jointCount(group), group == JointGroup::kHand ? 1.0 : 0.5);
}

}  // namespace

ServoBoard::ServoBoard(JointGroup group) : group_(group), targets_(restPosition(group)) {}

void ServoBoard::reset() {
  decoder_.reset();
  targets_ = restPosition(group_);
  enabled_ = false;
  drop_next_ = 0;
  nack_next_ = 0;
}

ServoBoardStats ServoBoard::stats() const {
  ServoBoardStats s = stats_;
  s.garbage_bytes = decoder_.stats().garbage_bytes;
  return s;
}

std::vector<std::uint8_t> ServoBoard::receive(const std::uint8_t* data, std::size_t size,
                                              std::vector<BoardCommand>* accepted) {
  std::vector<std::uint8_t> reply;
  for (const DecodeEvent& event : decoder_.feed(data, size)) {
    switch (event.kind) {
      case DecodeEvent::Kind::kFrame: handleFrame(event.frame, reply, accepted); break;
      case DecodeEvent::Kind::kBadCrc:
        ++stats_.bad_crc;
        nack(event.frame, NackError::kBadCrc, reply);
        break;
      case DecodeEvent::Kind::kBadLength:
        ++stats_.bad_length;
        nack(event.frame, NackError::kBadLength, reply);
        break;
    }
  }
  return reply;
}

void ServoBoard::nack(const Frame& frame, NackError error, std::vector<std::uint8_t>& reply) {
  ++stats_.nacked;
  const std::vector<std::uint8_t> bytes = encodeFrame(makeNack(tx_seq_++, frame.seq, error));
  reply.insert(reply.end(), bytes.begin(), bytes.end());
}

void ServoBoard::handleFrame(const Frame& frame, std::vector<std::uint8_t>& reply,
                             std::vector<BoardCommand>* accepted) {
  if (drop_next_ > 0) {
    --drop_next_;
    ++stats_.dropped;
    return;
  }
  if (nack_next_ > 0) {
    --nack_next_;
    ++stats_.injected;
    return nack(frame, nack_error_, reply);
  }
  const auto type = static_cast<MessageType>(frame.type);
  // The hand board has no wrist servo and vice versa: the other set message is unknown here,
  // which catches a node pointed at the wrong port on its first frame.
  const bool known =
      type == setMessageType(group_) || type == MessageType::kEnable || type == MessageType::kPing;
  if (!known) {
    ++stats_.unknown_type;
    return nack(frame, NackError::kUnknownType, reply);
  }
  if (static_cast<int>(frame.payload.size()) != expectedPayloadSize(frame.type)) {
    ++stats_.bad_length;
    return nack(frame, NackError::kBadLength, reply);
  }
  BoardCommand command;
  command.seq = frame.seq;
  command.type = type;
  if (type == MessageType::kEnable) {
    std::uint8_t value = 0;
    parseEnable(frame, value);
    if (value > 1) {
      ++stats_.bad_value;
      return nack(frame, NackError::kBadValue, reply);
    }
    enabled_ = value == 1;
  } else if (type != MessageType::kPing) {
    std::vector<std::uint16_t> wire;
    parseTargets(frame, wire);
    for (std::uint16_t v : wire)
      if (v > kWireFullScale) {
        ++stats_.bad_value;
        return nack(frame, NackError::kBadValue, reply);
      }
    // Torque off means the servos must not move; refusing (rather than storing) keeps the
    // PC's idea of "what the hand shows" honest, and the PC re-sends after enabling.
    if (!enabled_) {
      ++stats_.disabled;
      return nack(frame, NackError::kDisabled, reply);
    }
    for (std::size_t i = 0; i < wire.size(); ++i) targets_[i] = fromWire(wire[i]);
  }
  command.targets = targets_;
  command.enabled = enabled_;
  ++stats_.accepted;
  const std::vector<std::uint8_t> bytes =
      encodeFrame(makeAck(tx_seq_++, frame.seq, enabled_ ? kFlagEnabled : 0));
  reply.insert(reply.end(), bytes.begin(), bytes.end());
  if (accepted) accepted->push_back(std::move(command));
}

std::string describeCommand(JointGroup group, const BoardCommand& command) {
  std::string out = "seq " + std::to_string(command.seq);
  char buf[16];
  switch (command.type) {
    case MessageType::kSetFingers:
    case MessageType::kSetWrist:
      out += group == JointGroup::kHand ? " fingers" : " wrist";
      for (double t : command.targets) {
        std::snprintf(buf, sizeof(buf), " %.2f", t);
        out += buf;
      }
      break;
    case MessageType::kEnable: out += command.enabled ? " enable on" : " enable off"; break;
    case MessageType::kPing: out += " ping"; break;
    default: out += std::string(" ") + messageTypeName(static_cast<std::uint8_t>(command.type));
  }
  return out;
}

}  // namespace sign_hand::actuate
