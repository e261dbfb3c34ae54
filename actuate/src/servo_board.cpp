#include "sign_hand/actuate/servo_board.h"

#include <cstdio>

namespace sign_hand::actuate {

ServoBoard::ServoBoard(JointGroup group) : group_(group), core_(group, *this) {
  core_.reset(stored_, 0);
  syncTargets();
}

void ServoBoard::reset() {
  decoder_.reset();
  core_.reset(stored_, 0);
  syncTargets();
  drop_next_ = 0;
  nack_next_ = 0;
}

void ServoBoard::syncTargets() {
  targets_.resize(jointCount(group_));
  for (std::size_t i = 0; i < targets_.size(); ++i) targets_[i] = fromWire(core_.targets()[i]);
}

ServoBoardStats ServoBoard::stats() const {
  ServoBoardStats s = stats_;
  s.garbage_bytes = decoder_.stats().garbage_bytes;
  return s;
}

void ServoBoard::send(const std::uint8_t* bytes, std::size_t size) {
  if (reply_) reply_->insert(reply_->end(), bytes, bytes + size);
}

std::vector<std::uint8_t> ServoBoard::receive(const std::uint8_t* data, std::size_t size,
                                              std::vector<BoardCommand>* accepted,
                                              std::uint32_t now_ms) {
  std::vector<std::uint8_t> reply;
  reply_ = &reply;
  accepted_ = accepted;
  now_ms_ = now_ms;
  for (std::size_t i = 0; i < size; ++i) decoder_.feed(data[i], *this);
  reply_ = nullptr;
  accepted_ = nullptr;
  return reply;
}

void ServoBoard::tick(std::uint32_t now_ms) {
  core_.tick(now_ms);
  if (core_.safing()) core_.restReached();  // no servos here to wait for
  syncTargets();
}

void ServoBoard::onBadFrame(DecodeError error, std::uint8_t seq, std::uint8_t) {
  ++stats_.nacked;
  ++(error == DecodeError::kBadCrc ? stats_.bad_crc : stats_.bad_length);
  core_.handleBadFrame(error, seq);
}

void ServoBoard::onFrame(const FrameView& frame) {
  if (drop_next_ > 0) {
    --drop_next_;
    ++stats_.dropped;
    return;
  }
  if (nack_next_ > 0) {
    --nack_next_;
    ++stats_.injected;
    ++stats_.nacked;
    core_.nack(frame.seq, nack_error_);
    return;
  }
  const FrameOutcome outcome = core_.handleFrame(frame, now_ms_);
  if (!outcome.accepted) {
    ++stats_.nacked;
    switch (outcome.error) {
      case NackError::kUnknownType:
        ++stats_.unknown_type;
        break;
      case NackError::kBadLength:
        ++stats_.bad_length;
        break;
      case NackError::kBadValue:
        ++stats_.bad_value;
        break;
      case NackError::kDisabled:
        ++stats_.disabled;
        break;
      case NackError::kBadCrc:
        ++stats_.bad_crc;
        break;
    }
    return;
  }
  syncTargets();
  ++stats_.accepted;
  if (!accepted_) return;
  BoardCommand command;
  command.seq = frame.seq;
  command.type = static_cast<MessageType>(frame.type);
  command.targets = targets_;
  command.enabled = core_.enabled();
  accepted_->push_back(std::move(command));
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
    case MessageType::kEnable:
      out += command.enabled ? " enable on" : " enable off";
      break;
    case MessageType::kPing:
      out += " ping";
      break;
    default:
      out += std::string(" ") + messageTypeName(static_cast<std::uint8_t>(command.type));
  }
  return out;
}

}  // namespace sign_hand::actuate
