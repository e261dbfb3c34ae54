// Streaming decoder for the servo protocol: bytes go in as they arrive from the port, in any
// split (a frame over several reads, several frames in one read); complete frames come out.
//
// Resynchronisation: the decoder keeps the unparsed bytes. When a candidate frame fails (length
// over kMaxPayload, or CRC mismatch) it drops only the first sync byte and searches again, so a
// real frame hidden inside the bad one's bytes, or right after garbage, is still found. A frame
// whose length byte was corrupted upwards waits for bytes that never belong to it; the next
// frame (or the sender's retransmission) completes it, its CRC fails, and the rescan recovers
// the real frame: no timer is needed to heal.
//
// The decoding itself is the portable StreamDecoder (board_protocol.h) that the firmware runs;
// this class only collects its events into frames with vectors for the host.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include "sign_hand/actuate/board_protocol.h"
#include "sign_hand/actuate/serial_protocol.h"

namespace sign_hand::actuate {

struct DecoderStats {
  std::size_t frames = 0;         // good frames
  std::size_t bad_crc = 0;        // candidates rejected by the CRC
  std::size_t bad_length = 0;     // candidates with a length byte over kMaxPayload
  std::size_t garbage_bytes = 0;  // bytes discarded while hunting for a sync pair
};

// What the decoder found, in stream order.
struct DecodeEvent {
  enum class Kind { kFrame, kBadCrc, kBadLength };
  Kind kind = Kind::kFrame;
  // kFrame: the frame. kBadCrc / kBadLength: seq and type as received (untrustworthy, but the
  // board echoes the seq in its NACK so the PC can match it when only the payload was hit).
  Frame frame;
};

class FrameDecoder {
 public:
  // Appends bytes and returns every event they complete.
  std::vector<DecodeEvent> feed(const std::uint8_t* data, std::size_t size);
  std::vector<DecodeEvent> feed(const std::vector<std::uint8_t>& data) {
    return feed(data.data(), data.size());
  }
  // Forgets buffered bytes (after a reconnect: they belong to the old session).
  void reset() { decoder_.reset(); }
  std::size_t buffered() const { return decoder_.buffered(); }
  DecoderStats stats() const;

 private:
  StreamDecoder decoder_;
};

}  // namespace sign_hand::actuate
