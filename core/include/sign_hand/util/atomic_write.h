// Writing a whole file so that a reader (or a crash) sees the old file or the new one, never a
// part of it: the data goes to a temporary file beside the target ("<path>.tmp.<pid>"), is
// synced, and is renamed over the target. Model files, frame files, GRT exports and figures
// are all written this way.
#pragma once

#include <stdexcept>
#include <string>
#include <string_view>

namespace sign_hand::core {

class AtomicWriteError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Throws AtomicWriteError "<path>: <what failed>: <strerror>"; the temporary file is removed.
void writeFileAtomically(const std::string& path, std::string_view data);

}  // namespace sign_hand::core
