// USART0 at 115200 8N1: received bytes go through a 64-byte ring buffer filled by the RX
// interrupt; replies are written with a busy wait (a 9-byte ACK takes 0.8 ms, while the RX
// interrupt keeps receiving).
#pragma once

#include <stddef.h>
#include <stdint.h>

namespace fw {

void uartInit(uint32_t baud);
bool uartAvailable();
uint8_t uartRead();  // only after uartAvailable()
void uartWrite(const uint8_t* bytes, size_t size);
uint16_t uartOverruns();  // bytes lost: ring buffer full or hardware overrun

}  // namespace fw
