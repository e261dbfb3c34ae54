// Wire protocol: CRC, encoding, and the streaming decoder under every kind of damage.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <random>
#include <set>

#include "sign_hand/actuate/crc16.h"
#include "sign_hand/actuate/frame_decoder.h"
#include "sign_hand/actuate/serial_protocol.h"

using namespace sign_hand::actuate;

namespace {

using Bytes = std::vector<std::uint8_t>;

Bytes fingersFrame(std::uint8_t seq) {
  return encodeFrame(makeSetTargets(seq, JointGroup::kHand, {0.0, 1.0, 0.0, 0.0, 0.0}));
}

std::vector<Frame> framesOf(const std::vector<DecodeEvent>& events) {
  std::vector<Frame> out;
  for (const DecodeEvent& e : events)
    if (e.kind == DecodeEvent::Kind::kFrame) out.push_back(e.frame);
  return out;
}

}  // namespace

TEST(Crc16, MatchesTheCcittFalseCheckValue) {
  const char* check = "123456789";
  EXPECT_EQ(crc16Ccitt(reinterpret_cast<const std::uint8_t*>(check), std::strlen(check)), 0x29B1);
  EXPECT_EQ(crc16Ccitt(nullptr, 0), 0xFFFF);
}

TEST(Crc16, UpdateInPiecesEqualsOneShot) {
  const Bytes data = {1, 2, 3, 4, 5, 6, 7, 8, 9, 10};
  const std::uint16_t whole = crc16Ccitt(data.data(), data.size());
  const std::uint16_t part = crc16CcittUpdate(crc16Ccitt(data.data(), 4), data.data() + 4, 6);
  EXPECT_EQ(whole, part);
}

TEST(SerialProtocol, DigitOneFrameHasTheDocumentedBytes) {
  // docs/serial_protocol.md, example 1: digit "1" -> [0, 1, 0, 0, 0], seq 7.
  const Bytes bytes = fingersFrame(7);
  const Bytes expected_head = {0xA5, 0x5A, 0x07, 0x01, 0x0A, 0x00, 0x00, 0x10,
                               0x27, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00};
  ASSERT_EQ(bytes.size(), expected_head.size() + 2);
  EXPECT_TRUE(std::equal(expected_head.begin(), expected_head.end(), bytes.begin()));
  const std::uint16_t crc = crc16Ccitt(bytes.data() + 2, bytes.size() - 4);
  EXPECT_EQ(bytes[bytes.size() - 2], crc >> 8);
  EXPECT_EQ(bytes[bytes.size() - 1], crc & 0xFF);
  EXPECT_EQ(toHex(bytes).substr(0, 14), "A5 5A 07 01 0A");
}

TEST(SerialProtocol, ExamplesInTheSpecificationAreExact) {
  // docs/serial_protocol.md, "Examples": keep the two in step.
  EXPECT_EQ(toHex(fingersFrame(7)), "A5 5A 07 01 0A 00 00 10 27 00 00 00 00 00 00 A9 4A");
  EXPECT_EQ(
      toHex(encodeFrame(makeSetTargets(12, JointGroup::kHand, {0.4, 0.45, 0.45, 0.45, 0.45}))),
      "A5 5A 0C 01 0A A0 0F 94 11 94 11 94 11 94 11 EA 90");
  EXPECT_EQ(toHex(encodeFrame(makeSetTargets(8, JointGroup::kWrist, {1.0}))),
            "A5 5A 08 02 02 10 27 C7 DF");
  EXPECT_EQ(toHex(encodeFrame(makeSetTargets(9, JointGroup::kWrist, {0.5}))),
            "A5 5A 09 02 02 88 13 8A 1B");
  EXPECT_EQ(toHex(encodeFrame(makeEnable(0, true))), "A5 5A 00 03 01 01 FE 80");
  EXPECT_EQ(toHex(encodeFrame(makeEnable(1, false))), "A5 5A 01 03 01 00 98 15");
  EXPECT_EQ(toHex(encodeFrame(makePing(10))), "A5 5A 0A 04 00 C7 99");
  EXPECT_EQ(toHex(encodeFrame(makeAck(3, 7, kFlagEnabled))), "A5 5A 03 81 02 07 01 B3 84");
  EXPECT_EQ(toHex(encodeFrame(makeNack(4, 7, NackError::kBadCrc))), "A5 5A 04 82 02 07 01 4F 8C");
  EXPECT_EQ(toHex(encodeFrame(makeNack(5, 8, NackError::kDisabled))), "A5 5A 05 82 02 08 04 A5 46");
}

TEST(SerialProtocol, WireValuesClampAndRoundTrip) {
  EXPECT_EQ(toWire(0.0), 0);
  EXPECT_EQ(toWire(1.0), kWireFullScale);
  EXPECT_EQ(toWire(0.5), 5000);
  EXPECT_EQ(toWire(-3.0), 0);
  EXPECT_EQ(toWire(7.0), kWireFullScale);
  EXPECT_EQ(toWire(std::nan("")), 0);
  for (double v = 0.0; v <= 1.0; v += 0.0137) EXPECT_NEAR(fromWire(toWire(v)), v, 0.5e-4);
  EXPECT_DOUBLE_EQ(fromWire(60000), 1.0);
}

TEST(SerialProtocol, EveryMessageTypeRoundTrips) {
  const std::vector<Frame> frames = {
      makeSetTargets(0, JointGroup::kHand, {0.1, 0.2, 0.3, 0.4, 0.5}),
      makeSetTargets(1, JointGroup::kWrist, {1.0}),
      makeEnable(2, true),
      makeEnable(3, false),
      makePing(255),
      makeAck(4, 2, kFlagEnabled),
      makeNack(5, 9, NackError::kBadCrc),
  };
  Bytes stream;
  for (const Frame& f : frames) {
    const Bytes b = encodeFrame(f);
    stream.insert(stream.end(), b.begin(), b.end());
  }
  FrameDecoder decoder;
  const std::vector<Frame> out = framesOf(decoder.feed(stream));
  ASSERT_EQ(out.size(), frames.size());
  for (std::size_t i = 0; i < frames.size(); ++i) {
    EXPECT_EQ(out[i].seq, frames[i].seq);
    EXPECT_EQ(out[i].type, frames[i].type);
    EXPECT_EQ(out[i].payload, frames[i].payload);
  }
  std::vector<std::uint16_t> wire;
  ASSERT_TRUE(parseTargets(out[0], wire));
  EXPECT_EQ(wire, (std::vector<std::uint16_t>{1000, 2000, 3000, 4000, 5000}));
  ASSERT_TRUE(parseTargets(out[1], wire));
  EXPECT_EQ(wire, std::vector<std::uint16_t>{10000});
  std::uint8_t enable = 9;
  ASSERT_TRUE(parseEnable(out[2], enable));
  EXPECT_EQ(enable, 1);
  Reply reply;
  ASSERT_TRUE(parseReply(out[5], reply));
  EXPECT_TRUE(reply.ack);
  EXPECT_EQ(reply.seq, 2);
  EXPECT_EQ(reply.status, kFlagEnabled);
  ASSERT_TRUE(parseReply(out[6], reply));
  EXPECT_FALSE(reply.ack);
  EXPECT_EQ(reply.status, static_cast<std::uint8_t>(NackError::kBadCrc));
  EXPECT_EQ(decoder.stats().frames, frames.size());
  EXPECT_EQ(decoder.buffered(), 0u);
}

TEST(SerialProtocol, PayloadReadersRejectWrongSizes) {
  Frame f = makeSetTargets(0, JointGroup::kHand, {0, 0, 0, 0});  // four fingers
  std::vector<std::uint16_t> wire;
  EXPECT_FALSE(parseTargets(f, wire));
  EXPECT_FALSE(parseTargets(makePing(0), wire));
  std::uint8_t v;
  EXPECT_FALSE(parseEnable(makePing(0), v));
  Reply r;
  EXPECT_FALSE(parseReply(makeEnable(0, true), r));
  EXPECT_EQ(expectedPayloadSize(0x7F), -1);
  EXPECT_THROW(encodeFrame(Frame{0, 1, Bytes(kMaxPayload + 1, 0)}), std::length_error);
}

TEST(FrameDecoder, EveryByteSplitDecodesTheSameFrames) {
  const Bytes a = fingersFrame(1);
  const Bytes b = encodeFrame(makePing(2));
  Bytes stream = a;
  stream.insert(stream.end(), b.begin(), b.end());
  for (std::size_t cut1 = 0; cut1 <= stream.size(); ++cut1)
    for (std::size_t cut2 = cut1; cut2 <= stream.size(); ++cut2) {
      FrameDecoder d;
      std::vector<Frame> out = framesOf(d.feed(stream.data(), cut1));
      for (const Frame& f : framesOf(d.feed(stream.data() + cut1, cut2 - cut1))) out.push_back(f);
      for (const Frame& f : framesOf(d.feed(stream.data() + cut2, stream.size() - cut2)))
        out.push_back(f);
      ASSERT_EQ(out.size(), 2u) << "cuts " << cut1 << ", " << cut2;
      EXPECT_EQ(out[0].seq, 1);
      EXPECT_EQ(out[1].seq, 2);
      EXPECT_EQ(d.stats().bad_crc + d.stats().bad_length + d.stats().garbage_bytes, 0u);
    }
}

TEST(FrameDecoder, ByteAtATime) {
  const Bytes a = fingersFrame(42);
  FrameDecoder d;
  std::vector<Frame> out;
  for (std::uint8_t byte : a)
    for (const Frame& f : framesOf(d.feed(&byte, 1))) out.push_back(f);
  ASSERT_EQ(out.size(), 1u);
  EXPECT_EQ(out[0].seq, 42);
}

TEST(FrameDecoder, EverySingleBitFlipIsRejectedAndTheNextFrameSurvives) {
  const Bytes good = fingersFrame(3);
  const Bytes next = encodeFrame(makePing(4));
  for (std::size_t i = 0; i < good.size(); ++i)
    for (int bit = 0; bit < 8; ++bit) {
      Bytes stream = good;
      stream[i] ^= static_cast<std::uint8_t>(1u << bit);
      stream.insert(stream.end(), next.begin(), next.end());
      // A length corrupted upwards swallows the ping's bytes; the retransmission the sender
      // makes after its ACK timeout is what completes it, so feed that too.
      stream.insert(stream.end(), next.begin(), next.end());
      stream.insert(stream.end(), next.begin(), next.end());
      FrameDecoder d;
      const std::vector<Frame> out = framesOf(d.feed(stream));
      for (const Frame& f : out)
        EXPECT_NE(f.type, static_cast<std::uint8_t>(MessageType::kSetFingers))
            << "corrupt frame accepted: byte " << i << " bit " << bit;
      ASSERT_FALSE(out.empty()) << "lost sync: byte " << i << " bit " << bit;
      EXPECT_EQ(out.back().seq, 4);
      EXPECT_EQ(out.back().type, static_cast<std::uint8_t>(MessageType::kPing));
    }
}

TEST(FrameDecoder, EveryDroppedOrDoubledByteIsRejectedAndTheNextFrameSurvives) {
  const Bytes good = fingersFrame(3);
  const Bytes next = encodeFrame(makePing(4));
  for (std::size_t i = 0; i < good.size(); ++i)
    for (bool doubled : {false, true}) {
      Bytes stream = good;
      if (doubled)
        stream.insert(stream.begin() + i, good[i]);  // a byte received twice
      else
        stream.erase(stream.begin() + i);   // a byte lost
      for (int copy = 0; copy < 3; ++copy)  // the ping and its retransmissions
        stream.insert(stream.end(), next.begin(), next.end());
      // Doubling the first or last byte only adds a garbage byte outside an intact frame.
      const bool intact = doubled && (i == 0 || i + 1 == good.size());
      FrameDecoder d;
      const std::vector<Frame> out = framesOf(d.feed(stream));
      std::size_t fingers = 0;
      for (const Frame& f : out)
        fingers += f.type == static_cast<std::uint8_t>(MessageType::kSetFingers);
      EXPECT_EQ(fingers, intact ? 1u : 0u) << "byte " << i << (doubled ? " doubled" : " dropped");
      ASSERT_FALSE(out.empty()) << "lost sync: byte " << i;
      EXPECT_EQ(out.back().seq, 4);
      if (intact) {
        EXPECT_EQ(d.stats().garbage_bytes, 1u);
      }
    }
}

TEST(FrameDecoder, BadCrcIsCountedAndReported) {
  Bytes stream = fingersFrame(9);
  stream[7] ^= 0xFF;  // inside the payload
  FrameDecoder d;
  const std::vector<DecodeEvent> events = d.feed(stream);
  ASSERT_FALSE(events.empty());
  EXPECT_EQ(events.front().kind, DecodeEvent::Kind::kBadCrc);
  EXPECT_EQ(events.front().frame.seq, 9);  // for the NACK
  EXPECT_EQ(d.stats().bad_crc, 1u);
  EXPECT_EQ(d.stats().frames, 0u);
}

TEST(FrameDecoder, OversizedLengthIsRejectedWithoutWaiting) {
  Bytes stream = {kSync0, kSync1, 0x05, 0x01, static_cast<std::uint8_t>(kMaxPayload + 1)};
  const Bytes ping = encodeFrame(makePing(6));
  stream.insert(stream.end(), ping.begin(), ping.end());
  FrameDecoder d;
  const std::vector<DecodeEvent> events = d.feed(stream);
  ASSERT_EQ(events.size(), 2u);
  EXPECT_EQ(events[0].kind, DecodeEvent::Kind::kBadLength);
  EXPECT_EQ(events[1].kind, DecodeEvent::Kind::kFrame);
  EXPECT_EQ(events[1].frame.seq, 6);
  EXPECT_EQ(d.stats().bad_length, 1u);
}

TEST(FrameDecoder, GarbageBetweenFramesIsSkippedAndCounted) {
  const Bytes garbage = {0x00, 0xFF, 0x5A, 0xA5, 0x13, 0x37, 0xA5, 0xA5};
  Bytes stream = garbage;
  const Bytes a = fingersFrame(1);
  const Bytes b = encodeFrame(makeEnable(2, true));
  stream.insert(stream.end(), a.begin(), a.end());
  stream.insert(stream.end(), garbage.begin(), garbage.end());
  stream.insert(stream.end(), b.begin(), b.end());
  FrameDecoder d;
  const std::vector<Frame> out = framesOf(d.feed(stream));
  ASSERT_EQ(out.size(), 2u);
  EXPECT_EQ(out[0].seq, 1);
  EXPECT_EQ(out[1].seq, 2);
  EXPECT_GT(d.stats().garbage_bytes, 0u);
}

TEST(FrameDecoder, TruncatedFrameFollowedByAGoodOneResyncs) {
  const Bytes a = fingersFrame(1);
  const Bytes b = fingersFrame(2);
  Bytes stream(a.begin(), a.begin() + 9);  // a frame cut short (the cable was pulled mid-frame)
  stream.insert(stream.end(), b.begin(), b.end());
  stream.insert(stream.end(), b.begin(), b.end());  // the sender's retransmission
  FrameDecoder d;
  const std::vector<Frame> out = framesOf(d.feed(stream));
  ASSERT_FALSE(out.empty());
  for (const Frame& f : out) EXPECT_EQ(f.seq, 2);
  EXPECT_GE(d.stats().bad_crc, 1u);
}

TEST(FrameDecoder, RandomNoiseNeverYieldsAFrameThatWasNotSent) {
  std::mt19937 rng(1234);
  std::uniform_int_distribution<int> byte(0, 255);
  FrameDecoder d;
  std::set<std::uint8_t> seen;
  for (int round = 0; round < 200; ++round) {
    Bytes noise(static_cast<std::size_t>(byte(rng) % 40));
    for (auto& n : noise) n = static_cast<std::uint8_t>(byte(rng));
    const Bytes frame = encodeFrame(
        makeSetTargets(static_cast<std::uint8_t>(round), JointGroup::kWrist, {round / 200.0}));
    Bytes stream = noise;
    stream.insert(stream.end(), frame.begin(), frame.end());
    // Noise with a random length byte can swallow the frame; a retransmission follows.
    stream.insert(stream.end(), frame.begin(), frame.end());
    for (const Frame& f : framesOf(d.feed(stream))) {
      if (f.type != static_cast<std::uint8_t>(MessageType::kSetWrist)) continue;
      std::vector<std::uint16_t> wire;
      ASSERT_TRUE(parseTargets(f, wire));
      EXPECT_EQ(wire[0], toWire(f.seq / 200.0));
      seen.insert(f.seq);
    }
  }
  // Every frame got through (each was sent twice), and nothing else did.
  EXPECT_EQ(seen.size(), 200u);
}
