// CRC-32 (IEEE 802.3, the zlib/PNG polynomial), for the frame files' block checksums: an
// appended block of rows is committed only when its end line carries the CRC of exactly the
// bytes written before it, so a block torn by a power loss can never pass for a whole one.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string_view>

namespace sign_hand::core {

// Continues a CRC: crc32Update(crc32Update(0, a), b) == crc32 of a followed by b.
std::uint32_t crc32Update(std::uint32_t crc, std::string_view bytes);

}  // namespace sign_hand::core
