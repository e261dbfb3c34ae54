// A simulated session run to its end (or a frame limit) with the ground-truth span of every
// frame: the sim tests check spans, transitions and frames against each other.
#pragma once

#include <cstddef>
#include <vector>

#include "sign_hand/sim/session_simulator.h"

namespace sign_hand::test {

struct RecordedSession {
  std::vector<core::HandFrame> frames;
  std::vector<sim::GroundTruthSpan> spans;
  std::vector<std::size_t> span_of;  // per frame, index into spans
};

inline RecordedSession recordSession(sim::SessionSimulator& sim, std::size_t max_frames) {
  RecordedSession r;
  while (!sim.finished() && r.frames.size() < max_frames) {
    r.frames.push_back(sim.next());
    if (sim.spanStarted()) r.spans.push_back(sim.span());
    r.span_of.push_back(r.spans.size() - 1);
  }
  return r;
}

}  // namespace sign_hand::test
