// Hobby-servo pulses on PORTB from Timer1: every 20 ms the channels are pulsed one after the
// other (channel c rises when c-1 falls), each high for its width. The widths and which channels
// are driven are handed over between frames; the ISR owns PORTB's servo bits.
#pragma once

#include <stdint.h>

namespace fw {

void pwmInit();
// New widths (timer ticks) and driven-channel mask, taken at the next frame start. Call right
// after frameCount() changed: the last pulse has just ended, so no edge is near.
void pwmSet(const uint16_t* ticks, uint8_t drive_mask);
// The same, but only if the next frame has not started yet (the ISR takes the widths at a frame's
// start): a new command then shows in the very next frame instead of one later. False when the
// frame had already started; nothing is changed then.
bool pwmSetBeforeNextFrame(const uint16_t* ticks, uint8_t drive_mask);
// Incremented when a frame's last pulse has ended (every 20 ms).
uint8_t pwmFrameCount();
// Edges the ISR reached after their time (another interrupt held it off longer than the early
// wake-up); 0 in a healthy build.
uint16_t pwmLateEdges();

}  // namespace fw
