#include "sign_hand/data/frame_file.h"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <map>
#include <sstream>

namespace sign_hand::core {
namespace {

const char* const kAxes[3] = {"x", "y", "z"};

std::vector<std::string> buildColumns() {
  std::vector<std::string> c = {"subject", "label", "position", "sample", "frame_id", "stamp_s",
                                "valid",   "hand_side", "hands_in_view", "confidence"};
  auto vec = [&c](const std::string& prefix, const std::string& unit) {
    for (const char* a : kAxes) c.push_back(prefix + "_" + a + unit);
  };
  vec("palm_pos", "_m");
  vec("palm_vel", "_mps");
  vec("palm_normal", "");
  vec("hand_dir", "");
  for (int f = 0; f < kFingerCount; ++f) {
    const std::string n = fingerName(f);
    vec(n + "_tip", "_m");
    vec(n + "_tip_vel", "_mps");
    vec(n + "_dir", "");
    c.push_back(n + "_extended");
    for (int j = 0; j < kJointCount; ++j) vec(n + "_j" + std::to_string(j), "_m");
  }
  return c;
}

// Splits one CSV line on commas (the format never quotes: names are validated on write).
void splitRow(const std::string& line, std::vector<std::string_view>& out) {
  out.clear();
  std::size_t start = 0;
  for (std::size_t i = 0; i <= line.size(); ++i) {
    if (i == line.size() || line[i] == ',') {
      std::size_t end = i;
      if (end > start && line[end - 1] == '\r') --end;
      out.emplace_back(line.data() + start, end - start);
      start = i + 1;
    }
  }
}

bool parseDouble(std::string_view s, double& v) {
  const char* b = s.data();
  const char* e = s.data() + s.size();
  while (b < e && *b == ' ') ++b;
  auto r = std::from_chars(b, e, v);
  return r.ec == std::errc() && r.ptr == e;
}

bool parseInt(std::string_view s, long long& v) {
  auto r = std::from_chars(s.data(), s.data() + s.size(), v);
  return r.ec == std::errc() && r.ptr == s.data() + s.size();
}

void checkName(const std::string& what, const std::string& s) {
  if (s.find_first_of(",\n\r") != std::string::npos)
    throw FrameFileError(what + " '" + s + "' contains a comma or newline");
}

void appendNum(std::string& out, double v) {
  char buf[32];
  // Seven significant digits: 0.1 um on positions in metres, well under the Leap's own
  // resolution, and a third of the size of a full round-trip representation.
  int n = std::snprintf(buf, sizeof buf, "%.7g", v);
  out.append(buf, n);
}

}  // namespace

const std::vector<std::string>& frameFileColumns() {
  static const std::vector<std::string> kColumns = buildColumns();
  return kColumns;
}

std::string formatFrameRow(const LabelledFrame& lf) {
  checkName("subject", lf.subject);
  checkName("label", lf.label);
  checkName("position", lf.position);
  const HandFrame& f = lf.frame;
  std::string s;
  s.reserve(1400);
  s += lf.subject;
  s += ',';
  s += lf.label;
  s += ',';
  s += lf.position;
  s += ',';
  s += std::to_string(lf.sample);
  s += ',';
  s += std::to_string(f.frame_id);
  s += ',';
  char buf[32];
  s.append(buf, std::snprintf(buf, sizeof buf, "%.6f", f.stamp));
  s += f.valid ? ",1," : ",0,";
  s += handSideName(f.side);
  s += ',';
  s += std::to_string(f.hands_in_view);
  s += ',';
  appendNum(s, f.confidence);
  auto vec = [&s](const Vec3& v) {
    for (int i = 0; i < 3; ++i) {
      s += ',';
      appendNum(s, v[i]);
    }
  };
  vec(f.palm_position);
  vec(f.palm_velocity);
  vec(f.palm_normal);
  vec(f.hand_direction);
  for (const Finger& fi : f.fingers) {
    vec(fi.tip_position);
    vec(fi.tip_velocity);
    vec(fi.direction);
    s += fi.is_extended ? ",1" : ",0";
    for (const Vec3& j : fi.joints) vec(j);
  }
  return s;
}

FrameFileReadResult readFrameFile(const std::string& path, const FrameFileReadOptions& options) {
  std::ifstream in(path);
  if (!in) throw FrameFileError(path + ": cannot open: " + std::strerror(errno));

  FrameFileReadResult result;
  const auto& columns = frameFileColumns();
  std::vector<int> index_of(columns.size(), -1);  // column -> field index in this file
  std::size_t header_fields = 0;
  bool have_header = false;

  std::string line;
  std::vector<std::string_view> fields;
  std::size_t line_no = 0;
  auto report = [&](const std::string& msg) {
    ++result.rows_dropped;
    if (result.errors.size() < options.max_errors)
      result.errors.push_back(path + ":" + std::to_string(line_no) + ": " + msg);
  };

  while (std::getline(in, line)) {
    ++line_no;
    if (line.empty() || line[0] == '#' || line == "\r") continue;
    splitRow(line, fields);
    if (!have_header) {
      std::map<std::string, int> pos;
      for (std::size_t i = 0; i < fields.size(); ++i) pos[std::string(fields[i])] = static_cast<int>(i);
      for (std::size_t c = 0; c < columns.size(); ++c) {
        auto it = pos.find(columns[c]);
        if (it == pos.end())
          throw FrameFileError(path + ":" + std::to_string(line_no) + ": header lacks column '" +
                               columns[c] + "' (see datasets/README.md)");
        index_of[c] = it->second;
      }
      header_fields = fields.size();
      have_header = true;
      continue;
    }
    ++result.rows_read;
    if (fields.size() != header_fields) {
      report("expected " + std::to_string(header_fields) + " fields, found " +
             std::to_string(fields.size()));
      continue;
    }
    LabelledFrame lf;
    HandFrame& f = lf.frame;
    std::size_t c = 0;
    std::string bad;
    auto field = [&](std::size_t col) { return fields[index_of[col]]; };
    auto num = [&](double& v) {
      if (!bad.empty()) return;
      std::string_view s = field(c);
      if (!parseDouble(s, v)) bad = "column '" + columns[c] + "': not a number '" + std::string(s) + "'";
      else if (!std::isfinite(v)) bad = "column '" + columns[c] + "': non-finite value";
      ++c;
    };
    auto integer = [&](long long& v) {
      if (!bad.empty()) return;
      std::string_view s = field(c);
      if (!parseInt(s, v)) bad = "column '" + columns[c] + "': not an integer '" + std::string(s) + "'";
      ++c;
    };
    auto flag = [&](bool& v) {
      if (!bad.empty()) return;
      std::string_view s = field(c);
      if (s == "1") v = true;
      else if (s == "0") v = false;
      else bad = "column '" + columns[c] + "': expected 0 or 1, found '" + std::string(s) + "'";
      ++c;
    };
    auto vec = [&](Vec3& v) {
      for (int i = 0; i < 3; ++i) num(v[i]);
    };
    lf.subject = std::string(field(c++));
    lf.label = std::string(field(c++));
    lf.position = std::string(field(c++));
    long long iv = 0;
    integer(iv);
    lf.sample = static_cast<int>(iv);
    integer(iv);
    f.frame_id = iv;
    num(f.stamp);
    flag(f.valid);
    if (bad.empty()) {
      std::string_view side = field(c);
      if (side == "left") f.side = HandSide::kLeft;
      else if (side == "right") f.side = HandSide::kRight;
      else if (side == "unknown") f.side = HandSide::kUnknown;
      else bad = "column 'hand_side': expected left, right or unknown, found '" + std::string(side) + "'";
      ++c;
    }
    integer(iv);
    f.hands_in_view = static_cast<int>(iv);
    num(f.confidence);
    vec(f.palm_position);
    vec(f.palm_velocity);
    vec(f.palm_normal);
    vec(f.hand_direction);
    for (Finger& fi : f.fingers) {
      vec(fi.tip_position);
      vec(fi.tip_velocity);
      vec(fi.direction);
      flag(fi.is_extended);
      for (Vec3& j : fi.joints) vec(j);
    }
    if (!bad.empty()) {
      report(bad);
      continue;
    }
    if (!options.known_labels.empty() && !options.known_labels.count(lf.label)) {
      report("column 'label': unknown label '" + lf.label + "'");
      continue;
    }
    result.frames.push_back(std::move(lf));
  }
  if (!have_header) throw FrameFileError(path + ": no header row (empty file?)");
  return result;
}

namespace {
std::string headerLine() {
  std::string h;
  for (const auto& c : frameFileColumns()) {
    if (!h.empty()) h += ',';
    h += c;
  }
  return h;
}

void writeAll(int fd, const std::string& data, const std::string& path) {
  std::size_t done = 0;
  while (done < data.size()) {
    ssize_t n = ::write(fd, data.data() + done, data.size() - done);
    if (n < 0) {
      if (errno == EINTR) continue;
      throw FrameFileError(path + ": write failed: " + std::strerror(errno));
    }
    done += static_cast<std::size_t>(n);
  }
}
}  // namespace

void writeFrameFile(const std::string& path, const std::vector<LabelledFrame>& frames,
                    const std::vector<std::string>& comments) {
  const std::string tmp = path + ".tmp";
  std::string data;
  for (const auto& c : comments) data += "# " + c + "\n";
  data += headerLine() + "\n";
  for (const auto& f : frames) data += formatFrameRow(f) + "\n";
  int fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  if (fd < 0) throw FrameFileError(tmp + ": cannot create: " + std::strerror(errno));
  try {
    writeAll(fd, data, tmp);
  } catch (...) {
    ::close(fd);
    throw;
  }
  ::fsync(fd);
  ::close(fd);
  if (std::rename(tmp.c_str(), path.c_str()) != 0)
    throw FrameFileError(path + ": cannot rename from " + tmp + ": " + std::strerror(errno));
}

void appendFrameFile(const std::string& path, const std::vector<LabelledFrame>& frames) {
  int fd = ::open(path.c_str(), O_WRONLY | O_CREAT | O_APPEND, 0644);
  if (fd < 0) throw FrameFileError(path + ": cannot open for append: " + std::strerror(errno));
  std::string data;
  if (::lseek(fd, 0, SEEK_END) == 0) data += headerLine() + "\n";
  for (const auto& f : frames) data += formatFrameRow(f) + "\n";
  try {
    writeAll(fd, data, path);
  } catch (...) {
    ::close(fd);
    throw;
  }
  if (::fsync(fd) != 0) {
    int e = errno;
    ::close(fd);
    throw FrameFileError(path + ": fsync failed: " + std::strerror(e));
  }
  ::close(fd);
}

}  // namespace sign_hand::core
