// sign_hand servo board firmware (ATmega328P, 16 MHz): the serial protocol of
// docs/serial_protocol.md on USART0, hobby-servo pulses on PORTB. The protocol's decisions are
// the portable BoardCore (board_protocol.h), the same code the host's emulator runs; this file
// wires it to the UART, the EEPROM, the pulse generator, the clock and the watchdog.
#include <avr/interrupt.h>
#include <avr/io.h>
#include <avr/sleep.h>
#include <avr/wdt.h>

#include "board_config.h"
#include "servo_pwm.h"
#include "settings_store.h"
#include "sign_hand/actuate/board_protocol.h"
#include "uart.h"

using sign_hand::actuate::BoardCore;
using sign_hand::actuate::BoardIo;
using sign_hand::actuate::BoardSettings;
using sign_hand::actuate::ServoOutput;

// A pure virtual call cannot happen (every interface is implemented); if memory corruption made
// one, hang and let the watchdog reset the board.
extern "C" void __cxa_pure_virtual() {
  while (true) {
  }
}

namespace {

// The reset cause, saved and the watchdog stopped before anything else runs: after a watchdog
// reset the watchdog stays on with its shortest period, and would reset the board again
// while the C runtime is still initialising memory.
uint8_t g_reset_cause __attribute__((section(".noinit")));
extern "C" void saveResetCause() __attribute__((naked, used, section(".init3")));
extern "C" void saveResetCause() {
  g_reset_cause = MCUSR;
  MCUSR = 0;
  wdt_disable();
}

class FirmwareIo : public BoardIo {
 public:
  void send(const uint8_t* bytes, size_t size) override { fw::uartWrite(bytes, size); }
  void saveSettings(const BoardSettings& settings) override { fw::saveSettings(settings); }
};

FirmwareIo g_io;
BoardCore g_board(fw::kGroup, g_io);
ServoOutput g_output(fw::kChannels, fw::kTicksPerUs);
ServoOutput g_before_step(fw::kChannels, fw::kTicksPerUs);  // g_output before the last step

// Hands the output to the pulse generator; `immediate`: only if the next frame has not started.
bool publishPulses(const ServoOutput& output, bool immediate) {
  uint16_t ticks[fw::kChannels];
  const bool driving = g_board.driving();
  for (uint8_t c = 0; c < fw::kChannels; ++c) ticks[c] = output.ticks(c);
  const uint8_t mask = driving ? fw::kServoMask : 0;
  if (immediate ? !fw::pwmSetBeforeNextFrame(ticks, mask) : (fw::pwmSet(ticks, mask), false))
    return false;
  // Status reports 0.25 us units; 0 = not driven.
  for (uint8_t c = 0; c < fw::kChannels; ++c)
    g_board.pulse_qus[c] = driving ? static_cast<uint16_t>(ticks[c] * (4 / fw::kTicksPerUs)) : 0;
  return true;
}

bool sameTargets(const uint16_t* a, const uint16_t* b) {
  for (uint8_t c = 0; c < fw::kChannels; ++c)
    if (a[c] != b[c]) return false;
  return true;
}

}  // namespace

int main() {
  const BoardSettings settings = fw::loadSettings();
  g_board.reset(settings, g_reset_cause);
  g_output.jumpTo(g_board.settings(), g_board.targets());
  fw::uartInit(fw::kBaudRate);
  fw::pwmInit();
  g_before_step = g_output;
  publishPulses(g_output, false);
  // 250 ms: well above the longest legitimate stall (a calibration write, about 25 ms of
  // EEPROM programming) and short enough that a hung board lets go of its servos quickly.
  wdt_enable(WDTO_250MS);
  set_sleep_mode(SLEEP_MODE_IDLE);
  sei();

  uint32_t now_ms = 0;
  uint8_t frames_seen = fw::pwmFrameCount();
  bool rest_driven = false;
  while (true) {
    wdt_reset();
    uint16_t before[fw::kChannels];
    for (uint8_t c = 0; c < fw::kChannels; ++c) before[c] = g_board.targets()[c];
    const bool was_driving = g_board.driving();
    while (fw::uartAvailable()) g_board.receive(fw::uartRead(), now_ms);
    if (!sameTargets(before, g_board.targets()) || was_driving != g_board.driving()) {
      // A new command between two frames: redo the coming frame's slew step from where the last
      // frame was, so the command shows in the next frame rather than the one after.
      ServoOutput redo = g_before_step;
      redo.step(g_board.settings(), g_board.targets());
      if (publishPulses(redo, true)) g_output = redo;
    }
    const uint8_t frames = fw::pwmFrameCount();
    if (frames != frames_seen) {
      // One or more 20 ms servo frames ended: the clock, the link timeout, the slew step.
      const uint8_t elapsed = static_cast<uint8_t>(frames - frames_seen);
      frames_seen = frames;
      now_ms += 20UL * elapsed;
      g_board.tick(now_ms);
      bool settled = true;
      g_before_step = g_output;
      for (uint8_t i = 0; i < elapsed; ++i)
        settled = g_output.step(g_board.settings(), g_board.targets());
      // After a link loss, torque goes off once the rest pulse has been driven for a frame.
      if (g_board.safing() && settled && rest_driven) g_board.restReached();
      rest_driven = g_board.safing() && settled;
      g_board.rx_overruns = fw::uartOverruns();
      publishPulses(g_output, false);
    }
    // Sleep until the next interrupt (a byte, or the servo timer) unless work arrived meanwhile.
    cli();
    if (!fw::uartAvailable() && fw::pwmFrameCount() == frames_seen) {
      sleep_enable();
      sei();
      sleep_cpu();
      sleep_disable();
    }
    sei();
  }
}
