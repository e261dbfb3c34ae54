#include "sign_hand/actuate/frame_decoder.h"

#include <algorithm>

#include "sign_hand/actuate/crc16.h"

namespace sign_hand::actuate {

std::vector<DecodeEvent> FrameDecoder::feed(const std::uint8_t* data, std::size_t size) {
  buffer_.insert(buffer_.end(), data, data + size);
  std::vector<DecodeEvent> events;
  std::size_t pos = 0;  // start of the unexamined bytes; erased once at the end
  while (true) {
    // Hunt for the sync pair. A lone trailing 0xA5 is kept: its partner may be in the next read.
    std::size_t sync = pos;
    while (sync < buffer_.size() && !(buffer_[sync] == kSync0 &&
                                      (sync + 1 == buffer_.size() || buffer_[sync + 1] == kSync1)))
      ++sync;
    stats_.garbage_bytes += sync - pos;
    pos = sync;
    if (buffer_.size() - pos < kHeaderSize) break;

    const std::uint8_t length = buffer_[pos + 4];
    DecodeEvent event;
    event.frame.seq = buffer_[pos + 2];
    event.frame.type = buffer_[pos + 3];
    if (length > kMaxPayload) {
      // Cannot be a frame: drop this sync byte and look again from the next one.
      ++stats_.bad_length;
      event.kind = DecodeEvent::Kind::kBadLength;
      events.push_back(std::move(event));
      ++pos;
      continue;
    }
    const std::size_t total = kHeaderSize + length + kCrcSize;
    if (buffer_.size() - pos < total) break;  // wait for the rest

    const std::uint16_t expected = crc16Ccitt(buffer_.data() + pos + 2, kHeaderSize - 2 + length);
    const std::uint16_t received = static_cast<std::uint16_t>(
        (buffer_[pos + kHeaderSize + length] << 8) | buffer_[pos + kHeaderSize + length + 1]);
    if (expected != received) {
      ++stats_.bad_crc;
      event.kind = DecodeEvent::Kind::kBadCrc;
      events.push_back(std::move(event));
      ++pos;  // the real frame may start inside this candidate
      continue;
    }
    ++stats_.frames;
    event.kind = DecodeEvent::Kind::kFrame;
    event.frame.payload.assign(buffer_.begin() + pos + kHeaderSize,
                               buffer_.begin() + pos + kHeaderSize + length);
    events.push_back(std::move(event));
    pos += total;
  }
  buffer_.erase(buffer_.begin(), buffer_.begin() + pos);
  return events;
}

}  // namespace sign_hand::actuate
