#include "uart.h"

#include <avr/interrupt.h>
#include <avr/io.h>
#include <util/atomic.h>

namespace fw {
namespace {

constexpr uint8_t kRingSize = 64;  // power of two; > one frame (39) plus a retransmission's start
volatile uint8_t g_ring[kRingSize];
volatile uint8_t g_head = 0;  // written by the ISR
volatile uint8_t g_tail = 0;  // written by the main loop
volatile uint16_t g_overruns = 0;

}  // namespace

void uartInit(uint32_t baud) {
  // Double speed: 115200 baud is 2.1 % off at 16 MHz with U2X, 3.5 % without.
  const uint16_t ubrr = static_cast<uint16_t>((F_CPU / 4 / baud - 1) / 2);
  // U2X before the divisor: the chip does not care, but simavr derives its line timing when the
  // divisor is written, from the U2X bit at that moment.
  UCSR0A = _BV(U2X0);
  UBRR0H = static_cast<uint8_t>(ubrr >> 8);
  UBRR0L = static_cast<uint8_t>(ubrr);
  UCSR0C = _BV(UCSZ01) | _BV(UCSZ00);  // 8N1
  UCSR0B = _BV(RXEN0) | _BV(TXEN0) | _BV(RXCIE0);
}

bool uartAvailable() { return g_head != g_tail; }

uint8_t uartRead() {
  const uint8_t tail = g_tail;
  const uint8_t b = g_ring[tail];
  g_tail = static_cast<uint8_t>((tail + 1) & (kRingSize - 1));
  return b;
}

void uartWrite(const uint8_t* bytes, size_t size) {
  for (size_t i = 0; i < size; ++i) {
    while (!(UCSR0A & _BV(UDRE0))) {
    }
    UDR0 = bytes[i];
  }
}

uint16_t uartOverruns() {
  uint16_t v;
  ATOMIC_BLOCK(ATOMIC_RESTORESTATE) { v = g_overruns; }
  return v;
}

ISR(USART_RX_vect) {
  const bool hw_overrun = UCSR0A & _BV(DOR0);
  const uint8_t b = UDR0;
  const uint8_t head = g_head;
  const uint8_t next = static_cast<uint8_t>((head + 1) & (kRingSize - 1));
  if (hw_overrun || next == g_tail) ++g_overruns;
  if (next == g_tail) return;  // full: the byte is lost, the CRC and the PC's retry recover
  g_ring[head] = b;
  g_head = next;
}

}  // namespace fw
