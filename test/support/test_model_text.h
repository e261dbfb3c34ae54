// Edited model-file texts for the tests of the checks behind the body CRC (model_file.h): an
// edit changes the body, so without a new CRC every edited file would fail as "body CRC
// mismatch" and the check a test means would never run.
#pragma once

#include <cstdio>
#include <string>
#include <string_view>

#include "sign_hand/classify/model_file.h"

namespace sign_hand::test {

// `text` with its "[end] crc32 <hex>" line recomputed over the (edited) lines before it; text
// without such a line (version 1, truncated) is returned unchanged.
inline std::string resealedModel(const std::string& text) {
  const std::size_t end = text.rfind("\n[end] crc32 ");
  if (end == std::string::npos) return text;
  const std::string body = text.substr(0, end + 1);
  char crc[9];
  std::snprintf(crc, sizeof crc, "%08x",
                static_cast<unsigned>(sign_hand::core::modelFileBodyCrc(std::string_view(body))));
  const std::size_t after = text.find('\n', end + 1);
  return body + "[end] crc32 " + crc + (after == std::string::npos ? "" : text.substr(after));
}

}  // namespace sign_hand::test
