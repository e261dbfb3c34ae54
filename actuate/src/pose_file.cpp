#include "sign_hand/actuate/pose_file.h"

#include <cstdlib>
#include <fstream>
#include <sstream>

namespace sign_hand::actuate {
namespace {

std::string trim(const std::string& s) {
  const auto a = s.find_first_not_of(" \t\r");
  if (a == std::string::npos) return "";
  const auto b = s.find_last_not_of(" \t\r");
  return s.substr(a, b - a + 1);
}

// The line without its comment ('#' outside quotes).
std::string uncommented(const std::string& line) {
  bool quoted = false;
  for (std::size_t i = 0; i < line.size(); ++i) {
    if (line[i] == '"') quoted = !quoted;
    if (line[i] == '#' && !quoted) return line.substr(0, i);
  }
  return line;
}

// The ':' that ends the key (the first outside quotes).
std::size_t keyColon(const std::string& s) {
  bool quoted = false;
  for (std::size_t i = 0; i < s.size(); ++i) {
    if (s[i] == '"') quoted = !quoted;
    if (s[i] == ':' && !quoted) return i;
  }
  return std::string::npos;
}

bool parseNumber(const std::string& text, double& out) {
  const std::string t = trim(text);
  if (t.empty()) return false;
  char* end = nullptr;
  out = std::strtod(t.c_str(), &end);
  return end == t.c_str() + t.size();
}

}  // namespace

PoseFile parsePoseFile(const std::string& text, const std::string& source) {
  PoseFile out;
  std::map<std::string, std::vector<double>>* section = nullptr;
  std::istringstream in(text);
  std::string raw;
  int line_no = 0;
  auto fail = [&](const std::string& why) {
    throw PoseFileError(source + ":" + std::to_string(line_no) + ": " + why);
  };
  while (std::getline(in, raw)) {
    ++line_no;
    const std::string line = uncommented(raw);
    const std::string body = trim(line);
    if (body.empty()) continue;
    const bool top_level = line[0] != ' ' && line[0] != '\t';
    const auto colon = keyColon(body);
    if (colon == std::string::npos) fail("expected 'key: value'");
    std::string key = trim(body.substr(0, colon));
    const std::string value = trim(body.substr(colon + 1));
    if (top_level) {
      if (!value.empty()) fail("top-level key '" + key + "' must start a map");
      if (key == "hand") section = &out.hand;
      else if (key == "wrist") section = &out.wrist;
      else fail("unknown top-level key '" + key + "' (expected hand or wrist)");
      continue;
    }
    if (!section) fail("entry outside the hand: or wrist: map");
    if (key.size() >= 2 && key.front() == '"' && key.back() == '"') key = key.substr(1, key.size() - 2);
    if (key.empty()) fail("empty label");
    std::vector<double> values;
    double d = 0.0;
    if (!value.empty() && value.front() == '[') {
      if (value.back() != ']') fail("label '" + key + "': list without a closing ']'");
      std::stringstream items(value.substr(1, value.size() - 2));
      std::string item;
      while (std::getline(items, item, ',')) {
        if (!parseNumber(item, d)) fail("label '" + key + "': '" + trim(item) + "' is not a number");
        values.push_back(d);
      }
    } else {
      if (!parseNumber(value, d)) fail("label '" + key + "': '" + value + "' is not a number or a [list]");
      values.push_back(d);
    }
    if (section->count(key)) fail("label '" + key + "' given twice");
    (*section)[key] = values;
  }
  return out;
}

PoseFile readPoseFile(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw PoseFileError(path + ": cannot open pose table");
  std::stringstream ss;
  ss << in.rdbuf();
  return parsePoseFile(ss.str(), path);
}

}  // namespace sign_hand::actuate
