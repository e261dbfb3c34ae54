#include "sign_hand/data/frame_file.h"

#include "sign_hand/util/regular_file.h"

#include <fcntl.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>
#include <zlib.h>

#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <map>
#include <sstream>

#include "sign_hand/util/atomic_write.h"
#include "sign_hand/util/number_text.h"

namespace sign_hand::core {
namespace {

const char* const kAxes[3] = {"x", "y", "z"};
const char* const kBlockBegin = "#@block-begin";
const char* const kBlockEnd = "#@block-end";

// The block checksum: zlib's CRC-32 (IEEE 802.3, the PNG/gzip polynomial), continued over the
// bytes between the two marker lines; a block torn by a power loss can never pass for a whole one.
std::uint32_t blockCrc(std::uint32_t crc, std::string_view bytes) {
  return static_cast<std::uint32_t>(
      ::crc32_z(crc, reinterpret_cast<const Bytef*>(bytes.data()), bytes.size()));
}

std::vector<std::string> buildColumns() {
  std::vector<std::string> c = {"subject", "label", "position",  "sample",        "frame_id",
                                "stamp_s", "valid", "hand_side", "hands_in_view", "confidence"};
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

bool parseNumber(std::string_view s, double& v) {
  while (!s.empty() && s.front() == ' ') s.remove_prefix(1);
  return parseDouble(s, &v);
}

bool parseInt(std::string_view s, long long& v) {
  auto r = std::from_chars(s.data(), s.data() + s.size(), v);
  return r.ec == std::errc() && r.ptr == s.data() + s.size();
}

void checkName(const std::string& what, const std::string& s) {
  if (s.find_first_of(",\n\r") != std::string::npos)
    throw FrameFileError(what + " '" + s + "' contains a comma or newline");
}

// Comment and block-marker text: anything but a line break.
void checkLine(const std::string& what, const std::string& s) {
  if (s.find_first_of("\n\r") != std::string::npos)
    throw FrameFileError(what + " '" + s + "' contains a newline");
}

void appendNum(std::string& out, double v) {
  // Seven significant digits: 0.1 um on positions in metres, well under the Leap's own
  // resolution, and a third of the size of a full round-trip representation.
  out += formatSignificant(v, 7);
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
  s += formatFixed(f.stamp, 6);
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
  if (const std::string problem = regularFileProblem(path); !problem.empty())
    throw FrameFileError(path + ": " + problem);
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

  // An appended block (see frame_file.h): its rows wait in `pending` until the end line
  // proves the whole block reached the disk.
  bool in_block = false;
  std::size_t block_line = 0, block_lines = 0, block_rows = 0;
  std::uint32_t block_crc = 0;
  std::vector<LabelledFrame> pending;
  auto abandonBlock = [&](const std::string& why) {
    result.rows_uncommitted += block_rows;
    result.errors.push_back(path + ":" + std::to_string(block_line) + ": block of " +
                            std::to_string(block_rows) + " rows " + why + ": its rows are ignored");
    pending.clear();
    in_block = false;
  };

  while (std::getline(in, line)) {
    ++line_no;
    if (in.eof()) {  // no newline: the write of this line never finished
      result.torn_last_line = true;
      result.errors.push_back(path + ":" + std::to_string(line_no) +
                              ": incomplete last line (no newline; an interrupted write): ignored");
      break;
    }
    if (line.rfind(kBlockBegin, 0) == 0) {
      if (in_block) abandonBlock("begun here was never ended (an interrupted append)");
      in_block = true;
      block_line = line_no;
      block_lines = block_rows = 0;
      block_crc = 0;
      continue;
    }
    if (line.rfind(kBlockEnd, 0) == 0) {
      if (!in_block) {
        result.errors.push_back(path + ":" + std::to_string(line_no) +
                                ": block end without a begin: ignored");
        continue;
      }
      unsigned long rows = 0, crc = 0;
      const bool parsed = std::sscanf(line.c_str() + std::strlen(kBlockEnd), " rows=%lu crc32=%lx",
                                      &rows, &crc) == 2;
      if (!parsed || rows != block_lines || crc != block_crc) {
        abandonBlock(
            std::string("begun here fails its end line at line ") + std::to_string(line_no) +
            (parsed ? " (row count or crc32 mismatch: corrupt)" : " (unreadable end line)"));
        continue;
      }
      for (auto& f : pending) result.frames.push_back(std::move(f));
      pending.clear();
      in_block = false;
      continue;
    }
    if (in_block) {
      block_crc = blockCrc(block_crc, line);
      block_crc = blockCrc(block_crc, "\n");
      ++block_lines;
    }
    if (line.empty() || line[0] == '#' || line == "\r") continue;
    if (in_block && have_header) ++block_rows;
    splitRow(line, fields);
    if (!have_header) {
      std::map<std::string, int> pos;
      for (std::size_t i = 0; i < fields.size(); ++i)
        pos[std::string(fields[i])] = static_cast<int>(i);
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
      if (!parseNumber(s, v))
        bad = "column '" + columns[c] + "': not a number '" + std::string(s) + "'";
      else if (!std::isfinite(v))
        bad = "column '" + columns[c] + "': non-finite value";
      ++c;
    };
    auto integer = [&](long long& v) {
      if (!bad.empty()) return;
      std::string_view s = field(c);
      if (!parseInt(s, v))
        bad = "column '" + columns[c] + "': not an integer '" + std::string(s) + "'";
      ++c;
    };
    auto flag = [&](bool& v) {
      if (!bad.empty()) return;
      std::string_view s = field(c);
      if (s == "1")
        v = true;
      else if (s == "0")
        v = false;
      else
        bad = "column '" + columns[c] + "': expected 0 or 1, found '" + std::string(s) + "'";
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
      if (side == "left")
        f.side = HandSide::kLeft;
      else if (side == "right")
        f.side = HandSide::kRight;
      else if (side == "unknown")
        f.side = HandSide::kUnknown;
      else
        bad = "column 'hand_side': expected left, right or unknown, found '" + std::string(side) +
              "'";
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
    (in_block ? pending : result.frames).push_back(std::move(lf));
  }
  if (in_block) abandonBlock("begun here was never ended (an interrupted append)");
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
  std::string data;
  for (const auto& c : comments) data += "# " + c + "\n";
  data += headerLine() + "\n";
  for (const auto& f : frames) data += formatFrameRow(f) + "\n";
  try {
    writeFileAtomically(path, data);
  } catch (const AtomicWriteError& e) {
    throw FrameFileError(e.what());
  }
}

namespace {

std::string parentDirectory(const std::string& path) {
  const std::size_t slash = path.find_last_of('/');
  if (slash == std::string::npos) return ".";
  return slash == 0 ? "/" : path.substr(0, slash);
}

// A new file's directory entry is durable only once the directory itself is synced.
void syncDirectory(const std::string& path) {
  const std::string dir = parentDirectory(path);
  int fd = ::open(dir.c_str(), O_RDONLY | O_DIRECTORY);
  if (fd < 0)
    throw FrameFileError(dir + ": cannot open directory to sync it: " + std::strerror(errno));
  const int rc = ::fsync(fd);
  const int e = errno;
  ::close(fd);
  if (rc != 0) throw FrameFileError(dir + ": fsync of the directory failed: " + std::strerror(e));
}

}  // namespace

void appendFrameFile(const std::string& path, const std::vector<LabelledFrame>& frames,
                     const FrameAppendOptions& options) {
  checkLine("block note", options.note);
  for (const auto& c : options.comments_if_new) checkLine("comment", c);
  // Build the whole block first: a row that cannot be written (a bad name) throws before
  // anything reaches the file.
  std::string rows;
  for (const auto& f : frames) rows += formatFrameRow(f) + "\n";
  char end[64];
  std::snprintf(end, sizeof end, "%s rows=%zu crc32=%08x\n", kBlockEnd, frames.size(),
                static_cast<unsigned>(blockCrc(0, rows)));

  int fd = ::open(path.c_str(), O_RDWR | O_CREAT | O_APPEND, 0644);
  if (fd < 0) throw FrameFileError(path + ": cannot open for append: " + std::strerror(errno));
  auto fail = [&](const std::string& what) {
    const int e = errno;
    ::close(fd);
    throw FrameFileError(path + ": " + what +
                         (e ? std::string(": ") + std::strerror(e) : std::string()));
  };
  // One appender at a time (two recorders on one file would interleave their blocks' bytes).
  if (::flock(fd, LOCK_EX) != 0) fail("cannot lock");
  const off_t size = ::lseek(fd, 0, SEEK_END);
  if (size < 0) fail("cannot seek");
  if (size > 0) {
    char last = 0;
    if (::pread(fd, &last, 1, size - 1) != 1) fail("cannot read its last byte");
    if (last != '\n') {
      errno = 0;
      fail(
          "ends in an incomplete line (an interrupted write); recoverFrameFile() or the recorder "
          "repairs it");
    }
  }
  std::string data;
  if (size == 0) {
    for (const auto& c : options.comments_if_new) data += "# " + c + "\n";
    data += headerLine() + "\n";
  }
  data += kBlockBegin;
  if (!options.note.empty()) data += " " + options.note;
  data += "\n";
  data += rows;
  data += end;
  try {
    writeAll(fd, data, path);
  } catch (...) {
    // A short write (disk full) must not leave half a block behind: cut back to where it began.
    if (::ftruncate(fd, size) == 0) ::fsync(fd);
    ::close(fd);
    throw;
  }
  if (::fsync(fd) != 0) fail("fsync failed");
  ::close(fd);
  if (size == 0) syncDirectory(path);
}

FrameFileRecovery recoverFrameFile(const std::string& path) {
  FrameFileRecovery r;
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    if (errno == ENOENT) return r;
    throw FrameFileError(path + ": cannot open: " + std::strerror(errno));
  }
  r.existed = true;
  // Walk the lines; `safe` is the end of the last complete line that is not inside an open
  // block: everything up to it is either committed or readable as before.
  std::size_t offset = 0, safe = 0, safe_line = 0, line_no = 0, block_line = 0;
  bool in_block = false, torn = false;
  std::string line;
  while (std::getline(in, line)) {
    ++line_no;
    if (in.eof()) {
      torn = true;
      offset += line.size();
      break;
    }
    offset += line.size() + 1;
    if (line.rfind(kBlockBegin, 0) == 0) {
      in_block = true;
      block_line = line_no;
    } else if (line.rfind(kBlockEnd, 0) == 0) {
      in_block = false;
    }
    if (!in_block) {
      safe = offset;
      safe_line = line_no;
    }
  }
  if (offset == safe) return r;
  r.bytes_removed = offset - safe;
  r.first_line_removed = safe_line + 1;
  r.lines_removed = line_no - safe_line - (torn ? 1 : 0);
  r.message = path + ": removed " + std::to_string(r.bytes_removed) + " bytes from line " +
              std::to_string(r.first_line_removed) + " on (";
  if (in_block)
    r.message += "a block begun at line " + std::to_string(block_line) + " was never ended";
  if (torn) r.message += std::string(in_block ? ", and " : "") + "the last line was incomplete";
  r.message += "): the tail of an interrupted append, never acknowledged";
  in.close();
  if (::truncate(path.c_str(), static_cast<off_t>(safe)) != 0)
    throw FrameFileError(path + ": cannot truncate the interrupted tail: " + std::strerror(errno));
  int fd = ::open(path.c_str(), O_WRONLY);
  if (fd >= 0) {
    ::fsync(fd);
    ::close(fd);
  }
  return r;
}

}  // namespace sign_hand::core
