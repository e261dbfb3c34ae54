// Test and bench helper: the PC side of one simulated board, in simulated time (no pty, no
// pacing): send a frame, run the AVR until its answer has been decoded.
#pragma once

#include <string>
#include <vector>

#include "avr_board.h"
#include "sign_hand/actuate/frame_decoder.h"
#include "sign_hand/actuate/serial_protocol.h"

namespace sign_hand::firmware_sim {

inline std::string firmwareImage(const std::string& kind) {
  return std::string(SIGN_HAND_FIRMWARE_DIR) + "/sign_hand_" + kind + ".elf";
}

class SimLink {
 public:
  explicit SimLink(AvrBoard& board) : board_(board) {}

  // Writes `bytes` and runs until one reply frame arrives or `max_seconds` pass; the reply
  // frames decoded meanwhile are returned (empty on timeout).
  std::vector<actuate::Frame> sendRaw(const std::vector<std::uint8_t>& bytes,
                                      double max_seconds = 0.05) {
    board_.write(bytes);
    std::vector<actuate::Frame> replies;
    const std::uint64_t step = AvrBoard::kFrequency / 10000;  // 0.1 ms
    const std::uint64_t until =
        board_.cycle() + static_cast<std::uint64_t>(max_seconds * AvrBoard::kFrequency);
    while (replies.empty() && board_.cycle() < until) {
      if (!board_.run(step)) break;
      for (const actuate::DecodeEvent& e : decoder_.feed(board_.takeOutput()))
        if (e.kind == actuate::DecodeEvent::Kind::kFrame) replies.push_back(e.frame);
    }
    return replies;
  }
  std::vector<actuate::Frame> send(const actuate::Frame& frame, double max_seconds = 0.05) {
    return sendRaw(actuate::encodeFrame(frame), max_seconds);
  }
  // Sends and parses the single ACK/NACK; false when none came.
  bool transact(const actuate::Frame& frame, actuate::Reply& reply) {
    const std::vector<actuate::Frame> r = send(frame);
    return r.size() == 1 && actuate::parseReply(r[0], reply) && reply.seq == frame.seq;
  }
  std::uint8_t nextSeq() { return seq_++; }

 private:
  AvrBoard& board_;
  actuate::FrameDecoder decoder_;
  std::uint8_t seq_ = 0;
};

}  // namespace sign_hand::firmware_sim
