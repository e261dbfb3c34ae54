// CRC-16/CCITT-FALSE (poly 0x1021, init 0xFFFF, no reflection, no final xor; check value of
// "123456789" is 0x29B1). Chosen for the servo link because it is the CRC-16 every
// microcontroller library ships (avr-libc's _crc_xmodem_update is the same polynomial,
// unreflected) and it catches all burst errors up to 16 bits, which covers the single dropped or
// doubled byte a USB-serial bridge produces.
//
// The implementation is in the portable protocol code (board_protocol.h/.cpp), which the
// firmware compiles too: crc16Ccitt(), crc16CcittUpdate() and kCrc16Init.
#pragma once

#include "sign_hand/actuate/board_protocol.h"
