// Helpers the unit tests share: scratch files and text.
#pragma once

#include <unistd.h>

#include <fstream>
#include <sstream>
#include <string>

#include <gtest/gtest.h>

namespace sign_hand::test {

// A scratch file in gtest's temporary directory, unique to this process.
inline std::string tempPath(const std::string& name) {
  return ::testing::TempDir() + "sign_hand_" + std::to_string(::getpid()) + "_" + name;
}

inline std::string readAll(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

inline void writeAll(const std::string& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out << text;
}

// The 1-based number of the first line of `text` that starts with `prefix`; -1 if none.
inline int lineOf(const std::string& text, const std::string& prefix) {
  std::istringstream in(text);
  std::string line;
  for (int n = 1; std::getline(in, line); ++n)
    if (line.rfind(prefix, 0) == 0) return n;
  return -1;
}

// `text` with the first `from` replaced by `to`; a test failure when `from` is not in it.
inline std::string replaced(std::string text, const std::string& from, const std::string& to) {
  const std::size_t at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  if (at != std::string::npos) text.replace(at, from.size(), to);
  return text;
}

}  // namespace sign_hand::test
