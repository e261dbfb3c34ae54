// The real firmware image (.elf) running on simavr's ATmega328P, with the board's outside world
// as the harness sees it: bytes into and out of USART0, and the servo pins' pulses measured from
// simavr's pin-change callbacks at the cycle they happen. ROS-free; used by the firmware-in-the-
// loop node (firmware_board), the gtests and the timing bench.
//
// Time is simulated: run() advances the AVR by cycles as fast as the host allows. PtyBridge
// (pty_bridge.h) paces it to the wall clock and connects the UART to a pseudo-terminal.
#pragma once

#include <cstdint>
#include <deque>
#include <functional>
#include <string>
#include <vector>

struct avr_t;
struct avr_irq_t;

namespace sign_hand::firmware_sim {

struct Pulse {
  std::uint64_t rise = 0;  // cycle of the rising edge
  std::uint64_t fall = 0;  // cycle of the falling edge
  std::uint64_t width() const { return fall - rise; }
};

class AvrBoard {
 public:
  static constexpr std::uint32_t kFrequency = 16000000;  // Hz, the Uno/Nano crystal

  AvrBoard() = default;
  ~AvrBoard();
  AvrBoard(const AvrBoard&) = delete;
  AvrBoard& operator=(const AvrBoard&) = delete;

  // Loads the image onto a fresh ATmega328P; `channels` servo pins (PB0..) are watched.
  bool load(const std::string& elf_path, int channels, std::string& error);

  // Runs until the cycle counter has advanced by at least `cycles`. False once the core has
  // crashed or stopped (error() says why).
  bool run(std::uint64_t cycles);
  bool runSeconds(double seconds) { return run(static_cast<std::uint64_t>(seconds * kFrequency)); }
  std::uint64_t cycle() const;
  double seconds() const { return static_cast<double>(cycle()) / kFrequency; }

  // Queues bytes for USART0's receiver: simavr delivers them at the line rate the firmware set,
  // and the harness holds them back while its receive FIFO is full.
  void write(const std::uint8_t* data, std::size_t size);
  void write(const std::vector<std::uint8_t>& data) { write(data.data(), data.size()); }
  // Bytes the firmware transmitted since the last call.
  std::vector<std::uint8_t> takeOutput();
  std::size_t pendingInput() const { return input_.size(); }

  // The reset pin: the core restarts from its reset vector; EEPROM and flash survive.
  void reset();

  // Pulses on the servo pins. The callback sees every complete pulse (channel 0..channels-1).
  using PulseFn = std::function<void(int channel, const Pulse& pulse)>;
  void onPulse(PulseFn fn) { on_pulse_ = std::move(fn); }
  bool lastPulse(int channel, Pulse& pulse) const;  // false before the first one
  std::uint64_t pulses(int channel) const { return channels_.at(channel).count; }
  bool pinHigh(int channel) const { return channels_.at(channel).high; }

  // Instrumentation for the bench: cycle of each USART0 receive-interrupt entry, and of each byte
  // the firmware writes to UDR0.
  using CycleFn = std::function<void(std::uint64_t cycle)>;
  void onRxInterrupt(CycleFn fn) { on_rx_isr_ = std::move(fn); }
  using ByteFn = std::function<void(std::uint8_t byte, std::uint64_t cycle)>;
  void onTxByte(ByteFn fn) { on_tx_ = std::move(fn); }
  // Cycles the core spent sleeping (the firmware idles in SLEEP_MODE_IDLE between interrupts).
  std::uint64_t sleepingCycles() const { return sleeping_cycles_; }

  const std::string& error() const { return error_; }
  int channels() const { return static_cast<int>(channels_.size()); }

 private:
  struct Channel {
    bool high = false;
    std::uint64_t rise = 0;
    bool have_last = false;
    Pulse last;
    std::uint64_t count = 0;
  };
  static void pinChanged(avr_irq_t* irq, std::uint32_t value, void* param);
  static void uartOutput(avr_irq_t* irq, std::uint32_t value, void* param);
  static void uartXon(avr_irq_t* irq, std::uint32_t value, void* param);
  static void uartXoff(avr_irq_t* irq, std::uint32_t value, void* param);
  static void rxInterrupt(avr_irq_t* irq, std::uint32_t value, void* param);
  static void sleepHook(avr_t* avr, std::uint64_t how_long);
  void feedUart();

  avr_t* avr_ = nullptr;
  std::vector<Channel> channels_;
  struct PinHook {
    AvrBoard* self;
    int channel;
  };
  std::vector<PinHook> pin_hooks_;  // callback parameters, one per watched pin
  std::deque<std::uint8_t> input_;
  bool xoff_ = false;
  std::vector<std::uint8_t> output_;
  PulseFn on_pulse_;
  CycleFn on_rx_isr_;
  ByteFn on_tx_;
  std::uint64_t sleeping_cycles_ = 0;
  std::string error_;
};

}  // namespace sign_hand::firmware_sim
