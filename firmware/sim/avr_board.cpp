#include "avr_board.h"

#include <map>
#include <mutex>

extern "C" {
#include "avr_ioport.h"
#include "avr_uart.h"
#include "sim_avr.h"
#include "sim_cycle_timers.h"
#include "sim_elf.h"
#include "sim_interrupts.h"
#include "sim_irq.h"
}

namespace sign_hand::firmware_sim {
namespace {

constexpr std::uint8_t kUsartRxVector = 18;  // ATmega328P USART_RX_vect

// simavr's sleep hook carries no user pointer: find the board by its core.
// A cycle timer that does nothing: it only stops a sleeping core from skipping past the end of
// run(), so that bytes written afterwards arrive at the cycle they were written, not at the
// next firmware interrupt.
avr_cycle_count_t wakeUp(avr_t*, avr_cycle_count_t, void*) { return 0; }

std::mutex g_boards_mutex;
std::map<avr_t*, AvrBoard*> g_boards;

}  // namespace

AvrBoard::~AvrBoard() {
  if (!avr_) return;
  {
    std::lock_guard<std::mutex> lock(g_boards_mutex);
    g_boards.erase(avr_);
  }
  avr_terminate(avr_);
}

bool AvrBoard::load(const std::string& elf_path, int channels, std::string& error) {
  elf_firmware_t firmware{};
  if (elf_read_firmware(elf_path.c_str(), &firmware) != 0) {
    error = "cannot read firmware image " + elf_path;
    return false;
  }
  avr_ = avr_make_mcu_by_name("atmega328p");
  if (!avr_) {
    error = "simavr has no atmega328p core";
    return false;
  }
  avr_init(avr_);
  avr_->log = LOG_ERROR;
  firmware.frequency = kFrequency;
  avr_load_firmware(avr_, &firmware);
  avr_->frequency = kFrequency;
  {
    std::lock_guard<std::mutex> lock(g_boards_mutex);
    g_boards[avr_] = this;
  }
  // The harness paces time itself; simavr's default would usleep() through every sleep.
  avr_->sleep = &AvrBoard::sleepHook;

  // No console echo of the firmware's bytes, no usleep() when it polls the UART.
  std::uint32_t flags = 0;
  avr_ioctl(avr_, AVR_IOCTL_UART_SET_FLAGS('0'), &flags);
  avr_irq_t* uart = avr_io_getirq(avr_, AVR_IOCTL_UART_GETIRQ('0'), 0);
  avr_irq_register_notify(uart + UART_IRQ_OUTPUT, &AvrBoard::uartOutput, this);
  avr_irq_register_notify(uart + UART_IRQ_OUT_XON, &AvrBoard::uartXon, this);
  avr_irq_register_notify(uart + UART_IRQ_OUT_XOFF, &AvrBoard::uartXoff, this);
  avr_irq_register_notify(avr_get_interrupt_irq(avr_, kUsartRxVector) + AVR_INT_IRQ_RUNNING,
                          &AvrBoard::rxInterrupt, this);

  channels_.assign(channels, Channel{});
  pin_hooks_.clear();
  pin_hooks_.reserve(channels);
  for (int c = 0; c < channels; ++c) {
    pin_hooks_.push_back(PinHook{this, c});
    avr_irq_register_notify(avr_io_getirq(avr_, AVR_IOCTL_IOPORT_GETIRQ('B'), IOPORT_IRQ_PIN0 + c),
                            &AvrBoard::pinChanged, &pin_hooks_.back());
  }
  return true;
}

std::uint64_t AvrBoard::cycle() const { return avr_ ? avr_->cycle : 0; }

bool AvrBoard::run(std::uint64_t cycles) {
  if (!avr_) return false;
  const std::uint64_t until = avr_->cycle + cycles;
  avr_cycle_timer_register(avr_, cycles, &wakeUp, this);
  while (avr_->cycle < until) {
    feedUart();
    const int state = avr_run(avr_);
    if (state == cpu_Done || state == cpu_Crashed) {
      error_ = state == cpu_Done ? "the core stopped (sleep with interrupts off, or exit)"
                                 : "the core crashed (bad instruction or stack)";
      return false;
    }
  }
  return true;
}

void AvrBoard::write(const std::uint8_t* data, std::size_t size) {
  input_.insert(input_.end(), data, data + size);
  feedUart();
}

void AvrBoard::feedUart() {
  if (input_.empty() || xoff_ || !avr_) return;
  avr_irq_t* uart = avr_io_getirq(avr_, AVR_IOCTL_UART_GETIRQ('0'), 0);
  while (!input_.empty() && !xoff_) {
    const std::uint8_t b = input_.front();
    input_.pop_front();
    avr_raise_irq(uart + UART_IRQ_INPUT, b);
  }
}

std::vector<std::uint8_t> AvrBoard::takeOutput() {
  std::vector<std::uint8_t> out;
  out.swap(output_);
  return out;
}

void AvrBoard::reset() {
  if (!avr_) return;
  avr_reset(avr_);
  for (Channel& c : channels_) c.high = false;
  xoff_ = false;
}

bool AvrBoard::lastPulse(int channel, Pulse& pulse) const {
  const Channel& c = channels_.at(channel);
  if (!c.have_last) return false;
  pulse = c.last;
  return true;
}

void AvrBoard::pinChanged(avr_irq_t*, std::uint32_t value, void* param) {
  auto* hook = static_cast<PinHook*>(param);
  AvrBoard* self = hook->self;
  Channel& c = self->channels_[hook->channel];
  const std::uint64_t now = self->avr_->cycle;
  if (value && !c.high) {
    c.high = true;
    c.rise = now;
  } else if (!value && c.high) {
    c.high = false;
    c.last = Pulse{c.rise, now};
    c.have_last = true;
    ++c.count;
    if (self->on_pulse_) self->on_pulse_(hook->channel, c.last);
  }
}

void AvrBoard::uartOutput(avr_irq_t*, std::uint32_t value, void* param) {
  auto* self = static_cast<AvrBoard*>(param);
  self->output_.push_back(static_cast<std::uint8_t>(value));
  if (self->on_tx_) self->on_tx_(static_cast<std::uint8_t>(value), self->avr_->cycle);
}

void AvrBoard::uartXon(avr_irq_t*, std::uint32_t, void* param) {
  static_cast<AvrBoard*>(param)->xoff_ = false;
}

void AvrBoard::uartXoff(avr_irq_t*, std::uint32_t value, void* param) {
  static_cast<AvrBoard*>(param)->xoff_ = value != 0;
}

void AvrBoard::rxInterrupt(avr_irq_t*, std::uint32_t value, void* param) {
  auto* self = static_cast<AvrBoard*>(param);
  if (value && self->on_rx_isr_) self->on_rx_isr_(self->avr_->cycle);
}

void AvrBoard::sleepHook(avr_t* avr, std::uint64_t how_long) {
  std::lock_guard<std::mutex> lock(g_boards_mutex);
  auto it = g_boards.find(avr);
  if (it != g_boards.end()) it->second->sleeping_cycles_ += how_long;
}

}  // namespace sign_hand::firmware_sim
