// Portable: built by avr-gcc for the firmware and by the host compiler for the library (see the
// header). Integer arithmetic only; no allocation.
#include "sign_hand/actuate/board_protocol.h"

#include <string.h>

namespace sign_hand {
namespace actuate {

int expectedPayloadSize(uint8_t type) {
  switch (static_cast<MessageType>(type)) {
    case MessageType::kSetFingers:
      return 2 * kHandJointCount;
    case MessageType::kSetWrist:
      return 2 * kWristJointCount;
    case MessageType::kEnable:
      return 1;
    case MessageType::kPing:
      return 0;
    case MessageType::kSetCalibration:
      return static_cast<int>(kCalibrationPayload);
    case MessageType::kSetLinkTimeout:
      return 2;
    case MessageType::kGetStatus:
      return 0;
    default:
      return -1;
  }
}

// Bitwise rather than table-driven: a frame is at most 39 bytes, and 512 bytes of table would
// be a sixth of the ATmega328P's RAM.
uint16_t crc16CcittUpdate(uint16_t crc, const uint8_t* data, size_t size) {
  for (size_t i = 0; i < size; ++i) {
    crc ^= static_cast<uint16_t>(data[i]) << 8;
    for (uint8_t bit = 0; bit < 8; ++bit)
      crc = (crc & 0x8000) ? static_cast<uint16_t>((crc << 1) ^ 0x1021)
                           : static_cast<uint16_t>(crc << 1);
  }
  return crc;
}

size_t encodeFrameInto(uint8_t seq, uint8_t type, const uint8_t* payload, size_t length,
                       uint8_t* out) {
  if (length > kMaxPayload) return 0;
  out[0] = kSync0;
  out[1] = kSync1;
  out[2] = seq;
  out[3] = type;
  out[4] = static_cast<uint8_t>(length);
  if (length) memcpy(out + kHeaderSize, payload, length);
  // The CRC starts after the sync pair: the syncs are constant, so they add no protection.
  const uint16_t crc = crc16Ccitt(out + 2, kHeaderSize - 2 + length);
  out[kHeaderSize + length] = static_cast<uint8_t>(crc >> 8);
  out[kHeaderSize + length + 1] = static_cast<uint8_t>(crc & 0xFF);
  return kHeaderSize + length + kCrcSize;
}

// --- StreamDecoder ---------------------------------------------------------------------------

void StreamDecoder::drop(size_t count) {
  if (count >= size_) {
    size_ = 0;
    return;
  }
  memmove(buf_, buf_ + count, size_ - count);
  size_ = static_cast<uint8_t>(size_ - count);
}

void StreamDecoder::feed(uint8_t byte, FrameSink& sink) {
  // Invariant: after each feed() the buffer holds less than one complete candidate, so it
  // never needs more than kMaxFrameSize bytes.
  buf_[size_++] = byte;
  while (true) {
    size_t skip = 0;
    while (skip < size_ &&
           !(buf_[skip] == kSync0 && (skip + 1 == size_ || buf_[skip + 1] == kSync1)))
      ++skip;
    if (skip) {
      stats_.garbage_bytes += skip;
      drop(skip);
    }
    if (size_ < kHeaderSize) return;
    const uint8_t length = buf_[4];
    if (length > kMaxPayload) {
      ++stats_.bad_length;
      sink.onBadFrame(DecodeError::kBadLength, buf_[2], buf_[3]);
      drop(1);  // cannot be a frame: look again from the next byte
      continue;
    }
    const size_t total = kHeaderSize + length + kCrcSize;
    if (size_ < total) return;  // wait for the rest
    const uint16_t expected = crc16Ccitt(buf_ + 2, kHeaderSize - 2 + length);
    const uint16_t received =
        static_cast<uint16_t>((buf_[kHeaderSize + length] << 8) | buf_[kHeaderSize + length + 1]);
    if (expected != received) {
      ++stats_.bad_crc;
      sink.onBadFrame(DecodeError::kBadCrc, buf_[2], buf_[3]);
      drop(1);  // the real frame may start inside this candidate
      continue;
    }
    ++stats_.frames;
    const FrameView view{buf_[2], buf_[3], length, buf_ + kHeaderSize};
    sink.onFrame(view);
    drop(total);
  }
}

// --- Calibration and pulses ------------------------------------------------------------------

bool validCalibration(const ChannelCalibration& cal) {
  return cal.min_us >= kMinPulseUs && cal.max_us <= kMaxPulseUs && cal.min_us < cal.max_us &&
         (cal.flags & ~kCalInverted) == 0;
}

bool parseCalibration(const uint8_t* payload, uint8_t length, uint8_t& channel,
                      ChannelCalibration& cal) {
  if (length != kCalibrationPayload) return false;
  channel = payload[0];
  cal.min_us = readU16(payload + 1);
  cal.max_us = readU16(payload + 3);
  cal.flags = payload[5];
  cal.slew_us_per_s = readU16(payload + 6);
  return true;
}

void writeCalibration(uint8_t channel, const ChannelCalibration& cal, uint8_t* payload) {
  payload[0] = channel;
  writeU16(payload + 1, cal.min_us);
  writeU16(payload + 3, cal.max_us);
  payload[5] = cal.flags;
  writeU16(payload + 6, cal.slew_us_per_s);
}

uint16_t pulseTicks(const ChannelCalibration& cal, uint16_t wire, uint8_t ticks_per_us) {
  if (wire > kWireFullScale) wire = kWireFullScale;
  if (cal.flags & kCalInverted) wire = static_cast<uint16_t>(kWireFullScale - wire);
  const uint32_t span = static_cast<uint32_t>(cal.max_us - cal.min_us) * ticks_per_us;
  return static_cast<uint16_t>(cal.min_us * ticks_per_us +
                               (span * wire + kWireFullScale / 2) / kWireFullScale);
}

void ServoOutput::jumpTo(const BoardSettings& settings, const uint16_t* wire) {
  for (uint8_t c = 0; c < channels_; ++c)
    ticks_[c] = pulseTicks(settings.channels[c], wire[c], tpu_);
}

bool ServoOutput::step(const BoardSettings& settings, const uint16_t* wire) {
  bool settled = true;
  for (uint8_t c = 0; c < channels_; ++c) {
    const ChannelCalibration& cal = settings.channels[c];
    const uint16_t goal = pulseTicks(cal, wire[c], tpu_);
    // Ticks per 20 ms frame; at least one so a tiny slew still arrives.
    uint32_t max_step =
        static_cast<uint32_t>(cal.slew_us_per_s) * tpu_ / (1000000 / kFramePeriodUs);
    if (cal.slew_us_per_s == 0) max_step = 0xFFFF;
    if (max_step == 0) max_step = 1;
    uint16_t& now = ticks_[c];
    // The differences are positive (uint16_t promotes to int): compare them unsigned.
    if (now < goal)
      now = static_cast<uint16_t>(static_cast<uint32_t>(goal - now) > max_step ? now + max_step
                                                                               : goal);
    else if (now > goal)
      now = static_cast<uint16_t>(static_cast<uint32_t>(now - goal) > max_step ? now - max_step
                                                                               : goal);
    if (now != goal) settled = false;
  }
  return settled;
}

size_t writeStatus(const StatusReport& s, uint8_t* p) {
  p[0] = s.seq;
  p[1] = s.flags;
  p[2] = s.reset_cause;
  writeU16(p + 3, s.link_timeout_ms);
  writeU16(p + 5, s.frames);
  writeU16(p + 7, s.bad_crc);
  writeU16(p + 9, s.bad_length);
  writeU16(p + 11, s.garbage_bytes);
  writeU16(p + 13, s.rx_overruns);
  p[15] = s.channels;
  for (uint8_t c = 0; c < s.channels && c < kMaxChannels; ++c)
    writeU16(p + kStatusFixedSize + 2 * c, s.pulse_qus[c]);
  return kStatusFixedSize + 2 * s.channels;
}

bool parseStatus(const uint8_t* p, uint8_t length, StatusReport& s) {
  if (length < kStatusFixedSize) return false;
  const uint8_t channels = p[15];
  if (channels > kMaxChannels || length != kStatusFixedSize + 2 * channels) return false;
  s.seq = p[0];
  s.flags = p[1];
  s.reset_cause = p[2];
  s.link_timeout_ms = readU16(p + 3);
  s.frames = readU16(p + 5);
  s.bad_crc = readU16(p + 7);
  s.bad_length = readU16(p + 9);
  s.garbage_bytes = readU16(p + 11);
  s.rx_overruns = readU16(p + 13);
  s.channels = channels;
  for (uint8_t c = 0; c < channels; ++c) s.pulse_qus[c] = readU16(p + kStatusFixedSize + 2 * c);
  return true;
}

// --- BoardCore -------------------------------------------------------------------------------

BoardCore::BoardCore(JointGroup group, BoardIo& io) : group_(group), io_(io) {
  reset(BoardSettings(), 0);
}

void BoardCore::reset(const BoardSettings& settings, uint8_t reset_cause) {
  decoder_.reset();
  settings_ = settings;
  for (int c = 0; c < kMaxChannels; ++c) targets_[c] = restWire(group_);
  enabled_ = safing_ = link_lost_ = false;
  reset_cause_ = reset_cause;
  for (int c = 0; c < kMaxChannels; ++c) pulse_qus[c] = 0;
}

uint8_t BoardCore::flags() const {
  uint8_t f = 0;
  if (enabled_) f |= kFlagEnabled;
  if (link_lost_) f |= kFlagLinkLost;
  if (reset_cause_ & 0x08) f |= kFlagWatchdogReset;  // MCUSR's WDRF
  return f;
}

void BoardCore::receive(uint8_t byte, uint32_t now_ms) {
  now_ms_ = now_ms;
  decoder_.feed(byte, *this);
}

void BoardCore::tick(uint32_t now_ms) {
  now_ms_ = now_ms;
  if (!enabled_ || settings_.link_timeout_ms == 0) return;
  if (static_cast<uint32_t>(now_ms - last_rx_ms_) < settings_.link_timeout_ms) return;
  // The PC went quiet (cable, crash, hung node): rest the joints, then let go.
  enabled_ = false;
  link_lost_ = true;
  safing_ = true;
  for (int c = 0; c < kMaxChannels; ++c) targets_[c] = restWire(group_);
}

void BoardCore::onFrame(const FrameView& frame) { handleFrame(frame, now_ms_); }

void BoardCore::onBadFrame(DecodeError error, uint8_t seq, uint8_t) { handleBadFrame(error, seq); }

void BoardCore::handleBadFrame(DecodeError error, uint8_t seq) {
  nack(seq, error == DecodeError::kBadCrc ? NackError::kBadCrc : NackError::kBadLength);
}

void BoardCore::reply(uint8_t type, const uint8_t* payload, size_t length) {
  uint8_t out[kMaxFrameSize];
  const size_t n = encodeFrameInto(tx_seq_++, type, payload, length, out);
  io_.send(out, n);
}

void BoardCore::nack(uint8_t seq, NackError error) {
  const uint8_t payload[2] = {seq, static_cast<uint8_t>(error)};
  reply(static_cast<uint8_t>(MessageType::kNack), payload, 2);
}

void BoardCore::ack(uint8_t seq) {
  const uint8_t payload[2] = {seq, flags()};
  reply(static_cast<uint8_t>(MessageType::kAck), payload, 2);
}

FrameOutcome BoardCore::handleFrame(const FrameView& frame, uint32_t now_ms) {
  FrameOutcome out;
  last_rx_ms_ = now_ms;  // any well-formed frame proves the link alive
  const MessageType type = static_cast<MessageType>(frame.type);
  // The hand board has no wrist servo and vice versa: the other set message is unknown here,
  // which catches a node pointed at the wrong port on its first frame.
  const bool known = type == setMessageType(group_) || type == MessageType::kEnable ||
                     type == MessageType::kPing || type == MessageType::kSetCalibration ||
                     type == MessageType::kSetLinkTimeout || type == MessageType::kGetStatus;
  if (!known)
    out.error = NackError::kUnknownType;
  else if (frame.length != expectedPayloadSize(frame.type))
    out.error = NackError::kBadLength;
  else {
    out.accepted = true;
    switch (type) {
      case MessageType::kEnable:
        if (frame.payload[0] > 1) {
          out.accepted = false;
          out.error = NackError::kBadValue;
        } else {
          enabled_ = frame.payload[0] == 1;
          if (enabled_) link_lost_ = safing_ = false;
        }
        break;
      case MessageType::kSetFingers:
      case MessageType::kSetWrist: {
        for (uint8_t i = 0; i + 1 < frame.length; i += 2)
          if (readU16(frame.payload + i) > kWireFullScale) {
            out.accepted = false;
            out.error = NackError::kBadValue;
          }
        // Torque off means the servos must not move; refusing (rather than storing) keeps the
        // PC's idea of "what the hand shows" honest, and the PC re-sends after enabling.
        if (out.accepted && !enabled_) {
          out.accepted = false;
          out.error = NackError::kDisabled;
        }
        if (out.accepted)
          for (uint8_t i = 0; i < channels(); ++i) targets_[i] = readU16(frame.payload + 2 * i);
        break;
      }
      case MessageType::kSetCalibration: {
        uint8_t channel = 0;
        ChannelCalibration cal;
        parseCalibration(frame.payload, frame.length, channel, cal);
        if (channel >= channels() || !validCalibration(cal)) {
          out.accepted = false;
          out.error = NackError::kBadValue;
        } else {
          settings_.channels[channel] = cal;
          io_.saveSettings(settings_);
        }
        break;
      }
      case MessageType::kSetLinkTimeout:
        settings_.link_timeout_ms = readU16(frame.payload);
        io_.saveSettings(settings_);
        break;
      case MessageType::kGetStatus: {
        StatusReport s;
        s.seq = frame.seq;
        s.flags = flags();
        s.reset_cause = reset_cause_;
        s.link_timeout_ms = settings_.link_timeout_ms;
        const StreamStats& rx = decoder_.stats();
        s.frames = static_cast<uint16_t>(rx.frames);
        s.bad_crc = static_cast<uint16_t>(rx.bad_crc);
        s.bad_length = static_cast<uint16_t>(rx.bad_length);
        s.garbage_bytes = static_cast<uint16_t>(rx.garbage_bytes);
        s.rx_overruns = rx_overruns;
        s.channels = channels();
        for (uint8_t c = 0; c < s.channels; ++c) s.pulse_qus[c] = pulse_qus[c];
        uint8_t payload[kMaxPayload];
        const size_t n = writeStatus(s, payload);
        reply(static_cast<uint8_t>(MessageType::kStatus), payload, n);
        return out;
      }
      default:
        break;  // ping: nothing to change
    }
  }
  if (out.accepted)
    ack(frame.seq);
  else
    nack(frame.seq, out.error);
  return out;
}

}  // namespace actuate
}  // namespace sign_hand
