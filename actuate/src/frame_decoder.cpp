#include "sign_hand/actuate/frame_decoder.h"

namespace sign_hand::actuate {
namespace {

// Turns the portable decoder's callbacks into DecodeEvents.
class EventCollector : public FrameSink {
 public:
  explicit EventCollector(std::vector<DecodeEvent>& events) : events_(events) {}
  void onFrame(const FrameView& frame) override {
    DecodeEvent e;
    e.kind = DecodeEvent::Kind::kFrame;
    e.frame.seq = frame.seq;
    e.frame.type = frame.type;
    e.frame.payload.assign(frame.payload, frame.payload + frame.length);
    events_.push_back(std::move(e));
  }
  void onBadFrame(DecodeError error, std::uint8_t seq, std::uint8_t type) override {
    DecodeEvent e;
    e.kind =
        error == DecodeError::kBadCrc ? DecodeEvent::Kind::kBadCrc : DecodeEvent::Kind::kBadLength;
    e.frame.seq = seq;
    e.frame.type = type;
    events_.push_back(std::move(e));
  }

 private:
  std::vector<DecodeEvent>& events_;
};

}  // namespace

std::vector<DecodeEvent> FrameDecoder::feed(const std::uint8_t* data, std::size_t size) {
  std::vector<DecodeEvent> events;
  EventCollector collector(events);
  for (std::size_t i = 0; i < size; ++i) decoder_.feed(data[i], collector);
  return events;
}

DecoderStats FrameDecoder::stats() const {
  const StreamStats& s = decoder_.stats();
  DecoderStats out;
  out.frames = s.frames;
  out.bad_crc = s.bad_crc;
  out.bad_length = s.bad_length;
  out.garbage_bytes = s.garbage_bytes;
  return out;
}

}  // namespace sign_hand::actuate
