#include "servo_pwm.h"

#include <avr/interrupt.h>
#include <avr/io.h>
#include <util/atomic.h>

#include "board_config.h"

namespace fw {
namespace {

constexpr uint16_t kFrameTicks = static_cast<uint16_t>(20000UL * kTicksPerUs);  // 50 Hz
// The compare-A interrupt fires this early; the ISR then spins on the compare-B flag, set by the
// hardware at the exact edge tick, and writes the port. An edge is thus placed to within the
// 3-cycle spin loop, even when the UART interrupt (about 3 us) was running when A fired.
constexpr uint16_t kWakeEarly = 24 * kTicksPerUs;

volatile uint16_t g_width[kChannels];  // next frame's widths, from pwmSet()
volatile uint8_t g_mask = 0;
volatile uint8_t g_frames = 0;
volatile uint16_t g_late = 0;
volatile uint8_t g_starts =
    0;  // frame starts; == g_frames between a frame's end and the next start

// ISR-only state.
uint16_t s_width[kChannels];
uint8_t s_mask = 0;
uint8_t s_event = 0;  // 0..kChannels-1: channel s_event rises; kChannels: the last one falls
uint16_t s_edge = 0;  // tick of the pending edge
uint16_t s_frame_start = 0;

void schedule(uint16_t edge) {
  s_edge = edge;
  OCR1B = edge;
  OCR1A = static_cast<uint16_t>(edge - kWakeEarly);
}

}  // namespace

void pwmInit() {
  DDRB |= kServoMask;
  PORTB &= static_cast<uint8_t>(~kServoMask);
  TCCR1A = 0;          // normal mode, output compare pins disconnected: plain GPIO edges
  TCCR1B = _BV(CS11);  // clk / 8
  TCNT1 = 0;
  s_frame_start = 2000;  // first frame 1 ms after start
  s_event = 0;
  schedule(s_frame_start);
  TIFR1 = _BV(OCF1A) | _BV(OCF1B);
  TIMSK1 = _BV(OCIE1A);
}

void pwmSet(const uint16_t* ticks, uint8_t drive_mask) {
  ATOMIC_BLOCK(ATOMIC_RESTORESTATE) {
    for (uint8_t c = 0; c < kChannels; ++c) g_width[c] = ticks[c];
    g_mask = drive_mask;
  }
}

bool pwmSetBeforeNextFrame(const uint16_t* ticks, uint8_t drive_mask) {
  ATOMIC_BLOCK(ATOMIC_RESTORESTATE) {
    if (g_starts != g_frames) return false;
    for (uint8_t c = 0; c < kChannels; ++c) g_width[c] = ticks[c];
    g_mask = drive_mask;
  }
  return true;
}

uint8_t pwmFrameCount() { return g_frames; }

uint16_t pwmLateEdges() {
  uint16_t v;
  ATOMIC_BLOCK(ATOMIC_RESTORESTATE) { v = g_late; }
  return v;
}

ISR(TIMER1_COMPA_vect) {
  const uint8_t event = s_event;
  if (event == 0) {  // frame start: take the widths handed over since the last frame
    for (uint8_t c = 0; c < kChannels; ++c) s_width[c] = g_width[c];
    s_mask = g_mask;
    ++g_starts;
  }
  const uint8_t port = event < kChannels ? static_cast<uint8_t>(s_mask & (1u << event)) : 0;
  if (TIFR1 & _BV(OCF1B)) ++g_late;
  while (!(TIFR1 & _BV(OCF1B))) {
  }
  PORTB = static_cast<uint8_t>((PORTB & ~kServoMask) | port);
  TIFR1 = _BV(OCF1B);
  if (event < kChannels) {
    s_event = static_cast<uint8_t>(event + 1);
    schedule(static_cast<uint16_t>(s_edge + s_width[event]));
  } else {
    s_event = 0;
    s_frame_start = static_cast<uint16_t>(s_frame_start + kFrameTicks);
    schedule(s_frame_start);
    ++g_frames;
  }
}

}  // namespace fw
