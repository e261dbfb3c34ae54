#include "sign_hand/actuate/crc16.h"

namespace sign_hand::actuate {

// Bitwise rather than table-driven: a frame is at most 39 bytes, and this is exactly the loop
// the board firmware runs, which makes the two easy to compare.
std::uint16_t crc16CcittUpdate(std::uint16_t crc, const std::uint8_t* data, std::size_t size) {
  for (std::size_t i = 0; i < size; ++i) {
    crc ^= static_cast<std::uint16_t>(data[i]) << 8;
    for (int bit = 0; bit < 8; ++bit)
      crc = (crc & 0x8000) ? static_cast<std::uint16_t>((crc << 1) ^ 0x1021)
                           : static_cast<std::uint16_t>(crc << 1);
  }
  return crc;
}

}  // namespace sign_hand::actuate
