// CRC-16/CCITT-FALSE (poly 0x1021, init 0xFFFF, no reflection, no final xor; check value of
// "123456789" is 0x29B1). Chosen for the servo link because every microcontroller vendor ships
// it (AVR's _crc_ccitt_update is the same polynomial) and it catches all burst errors up to
// 16 bits, which covers the single dropped or doubled byte a USB-serial bridge produces.
#pragma once

#include <cstddef>
#include <cstdint>

namespace sign_hand::actuate {

constexpr std::uint16_t kCrc16Init = 0xFFFF;

// Continues a running CRC over `size` more bytes (start with kCrc16Init).
std::uint16_t crc16CcittUpdate(std::uint16_t crc, const std::uint8_t* data, std::size_t size);

inline std::uint16_t crc16Ccitt(const std::uint8_t* data, std::size_t size) {
  return crc16CcittUpdate(kCrc16Init, data, size);
}

}  // namespace sign_hand::actuate
