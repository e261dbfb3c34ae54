#include "sign_hand/classify/model_file.h"

#include "sign_hand/util/regular_file.h"

#include <unistd.h>
#include <zlib.h>

#include <cctype>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <iterator>
#include <mutex>
#include <set>
#include <sstream>
#include <string_view>
#include <system_error>

#include "sign_hand/util/atomic_write.h"
#include "sign_hand/util/number_text.h"

namespace sign_hand::core {
namespace {

// A model is a few hundred kilobytes; anything far larger is not a model file, and reading
// it whole could exhaust memory.
constexpr std::streamoff kMaxModelFileBytes = 64LL * 1024 * 1024;
// Lines and words longer than this are reported, not echoed in full.
constexpr std::size_t kMaxEchoChars = 40;

std::string echo(const std::string& s) {
  std::string out;
  for (char c : s.substr(0, kMaxEchoChars)) {
    const auto u = static_cast<unsigned char>(c);
    out += (u >= 0x20 && u < 0x7f) ? c : '?';
  }
  if (s.size() > kMaxEchoChars) out += "...";
  return "'" + out + "'";
}

std::vector<std::string> splitWords(const std::string& line) {
  std::vector<std::string> words;
  std::size_t i = 0;
  while (i < line.size()) {
    while (i < line.size() && std::isspace(static_cast<unsigned char>(line[i]))) ++i;
    std::size_t j = i;
    while (j < line.size() && !std::isspace(static_cast<unsigned char>(line[j]))) ++j;
    if (j > i) words.push_back(line.substr(i, j - i));
    i = j;
  }
  return words;
}

bool blankOrComment(const std::string& line) {
  for (char c : line) {
    if (c == '#') return true;
    if (!std::isspace(static_cast<unsigned char>(c))) return false;
  }
  return true;
}

// "[name]" -> name; "" if the line is not a section header.
std::string sectionName(const std::string& line) {
  const std::vector<std::string> w = splitWords(line);
  if (w.size() != 1 || w[0].size() < 3 || w[0].front() != '[' || w[0].back() != ']') return "";
  return w[0].substr(1, w[0].size() - 2);
}

std::string hex8(std::uint32_t v) {
  char buf[9];
  std::snprintf(buf, sizeof buf, "%08x", static_cast<unsigned>(v));
  return buf;
}

std::mutex& noteMutex() {
  static std::mutex m;
  return m;
}

ModelFileNoteSink& noteSink() {
  static ModelFileNoteSink sink = [](const std::string& note) {
    std::cerr << "note: " << note << std::endl;
  };
  return sink;
}

void emitNote(const std::string& note) {
  std::lock_guard<std::mutex> lock(noteMutex());
  if (noteSink()) noteSink()(note);
}

bool validWord(const std::string& w) {
  if (w.empty()) return false;
  for (char c : w) {
    const auto u = static_cast<unsigned char>(c);
    if (std::isspace(u) || u < 0x20 || u == 0x7f) return false;
  }
  return true;
}

}  // namespace

// The body checksum: zlib's CRC-32 (as the frame files' blocks) over every byte of the file
// before the [end] line, the magic and version line included.
std::uint32_t modelFileBodyCrc(std::string_view body) {
  return static_cast<std::uint32_t>(
      ::crc32_z(0L, reinterpret_cast<const Bytef*>(body.data()), body.size()));
}

ModelFileNoteSink setModelFileNoteSink(ModelFileNoteSink sink) {
  std::lock_guard<std::mutex> lock(noteMutex());
  ModelFileNoteSink old = std::move(noteSink());
  noteSink() = std::move(sink);
  return old;
}

std::string formatModelNumber(double value) { return formatDouble(value); }

bool parseModelNumber(const std::string& word, double* value) {
  if (word.empty()) return false;
  // printf-style writers may emit a sign; the from_chars syntax does not take it
  const std::string_view text = word[0] == '+' ? std::string_view(word).substr(1) : word;
  double v = 0.0;
  if (!parseDouble(text, &v) || !std::isfinite(v)) return false;
  *value = v;
  return true;
}

// ---------------------------------------------------------------------------------------------
// ModelSection

void ModelSection::fail(int line, const std::string& message) const {
  throw ModelFileError(path_ + ":" + std::to_string(line) + ": [" + name_ + "] " + message);
}

const ModelSection::Entry& ModelSection::entry(const std::string& key) const {
  const auto it = entries_.find(key);
  if (it == entries_.end()) fail(line_, "missing key '" + key + "'");
  return it->second;
}

std::string ModelSection::word(const std::string& key) const {
  const Entry& e = entry(key);
  if (e.values.size() != 1)
    fail(e.line, "'" + key + "' needs exactly one value, has " + std::to_string(e.values.size()));
  return e.values[0];
}

std::vector<std::string> ModelSection::words(const std::string& key) const {
  const Entry& e = entry(key);
  if (e.values.empty()) fail(e.line, "'" + key + "' has no value");
  return e.values;
}

double ModelSection::number(const std::string& key) const { return numbers(key, 1)[0]; }

long long ModelSection::integer(const std::string& key, long long min, long long max) const {
  const Entry& e = entry(key);
  if (e.values.size() != 1)
    fail(e.line, "'" + key + "' needs exactly one value, has " + std::to_string(e.values.size()));
  const std::string& w = e.values[0];
  long long v = 0;
  const auto r = std::from_chars(w.data(), w.data() + w.size(), v);
  if (r.ec != std::errc() || r.ptr != w.data() + w.size())
    fail(e.line, "'" + key + "': " + echo(w) + " is not an integer");
  if (v < min || v > max)
    fail(e.line, "'" + key + "' = " + w + " is outside [" + std::to_string(min) + ", " +
                     std::to_string(max) + "]");
  return v;
}

std::vector<double> ModelSection::numbers(const std::string& key, int count) const {
  const Entry& e = entry(key);
  if (count >= 0 && e.values.size() != static_cast<std::size_t>(count))
    fail(e.line, "'" + key + "' needs " + std::to_string(count) + " values, has " +
                     std::to_string(e.values.size()));
  if (e.values.empty()) fail(e.line, "'" + key + "' has no value");
  std::vector<double> out(e.values.size());
  for (std::size_t i = 0; i < e.values.size(); ++i)
    if (!parseModelNumber(e.values[i], &out[i]))
      fail(e.line, "'" + key + "' value " + std::to_string(i + 1) + " " + echo(e.values[i]) +
                       " is not a finite number");
  return out;
}

// ---------------------------------------------------------------------------------------------
// ModelFileReader

void ModelFileReader::fail(const std::string& message) const {
  throw ModelFileError(path_ + ": " + message);
}

bool ModelFileReader::has(const std::string& name) const {
  for (const ModelSection& s : sections_)
    if (s.name() == name) return true;
  return false;
}

const ModelSection& ModelFileReader::section(const std::string& name) const {
  for (const ModelSection& s : sections_)
    if (s.name() == name) return s;
  fail("missing section [" + name + "]");
}

ModelFileReader ModelFileReader::read(const std::string& path,
                                      const std::vector<std::string>& raw_sections) {
  ModelFileReader r;
  r.path_ = path;
  // stat() first: a FIFO would block the open, a directory has no meaningful size.
  std::uintmax_t size = 0;
  const std::string problem = regularFileProblem(path, &size);
  if (!problem.empty()) r.fail(problem);
  if (size == 0) r.fail("empty file (not a model)");
  if (size > static_cast<std::uintmax_t>(kMaxModelFileBytes))
    r.fail("file of " + std::to_string(size) + " bytes is too large for a model");
  std::string bytes;
  {
    std::ifstream file(path, std::ios::binary);
    if (!file) r.fail("cannot open model file");
    bytes.assign(std::istreambuf_iterator<char>(file), std::istreambuf_iterator<char>());
    if (file.bad()) r.fail("read error");
  }
  std::istringstream in(bytes);

  const std::set<std::string> raw(raw_sections.begin(), raw_sections.end());
  auto at = [&path](int line, const std::string& m) {
    throw ModelFileError(path + ":" + std::to_string(line) + ": " + m);
  };

  std::string line;
  int n = 0;
  // Header: the first line is the magic and the version.
  if (!std::getline(in, line)) r.fail("empty file (not a model)");
  ++n;
  if (!line.empty() && line.back() == '\r') line.pop_back();
  {
    const std::vector<std::string> w = splitWords(line);
    if (w.empty() || w[0] != kModelFileMagic)
      at(1, std::string("not a sign_hand model (expected '") + kModelFileMagic +
                " <version>', found " + echo(line) + ")");
    int version = 0;
    if (w.size() != 2) at(1, "header needs exactly a magic and a version");
    const auto res = std::from_chars(w[1].data(), w[1].data() + w[1].size(), version);
    if (res.ec != std::errc() || res.ptr != w[1].data() + w[1].size())
      at(1, "version " + echo(w[1]) + " is not an integer");
    if (version < kModelFileOldestVersion || version > kModelFileVersion)
      at(1, "unsupported model file version " + std::to_string(version) +
                " (this build reads versions " + std::to_string(kModelFileOldestVersion) + " to " +
                std::to_string(kModelFileVersion) + ")");
    r.version_ = version;
  }

  bool ended = false;
  bool checked = false;  // the [end] line carried a CRC and it matched
  ModelSection* current = nullptr;
  for (std::streamoff line_start = in.tellg(); std::getline(in, line); line_start = in.tellg()) {
    ++n;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (ended) {
      if (!blankOrComment(line)) at(n, "text after [end]");
      continue;
    }
    if (blankOrComment(line)) continue;
    if (const std::vector<std::string> w = splitWords(line); w[0] == "[end]") {
      // "[end]" (version 1) or "[end] crc32 <8 hex digits>" (version 2 and later). A CRC that
      // is present is checked whatever the version says: a damaged version digit must not
      // switch the check off.
      ended = true;
      current = nullptr;
      if (w.size() == 1) {
        if (r.version_ >= 2)
          at(n, "the [end] line has no body CRC ('[end] crc32 <hex>'), which version " +
                    std::to_string(r.version_) + " requires: the file is damaged or truncated");
        continue;
      }
      std::uint32_t stated = 0;
      const std::string& hex = w.size() == 3 ? w[2] : std::string();
      const auto res = std::from_chars(hex.data(), hex.data() + hex.size(), stated, 16);
      if (w.size() != 3 || w[1] != "crc32" || hex.size() != 8 || res.ec != std::errc() ||
          res.ptr != hex.data() + hex.size())
        at(n,
           "the [end] line must be '[end]' or '[end] crc32 <8 hex digits>', found " + echo(line));
      const std::uint32_t actual =
          modelFileBodyCrc(std::string_view(bytes).substr(0, static_cast<std::size_t>(line_start)));
      if (actual != stated)
        at(n, "body CRC mismatch: the [end] line says crc32 " + hex + ", the " +
                  std::to_string(n - 1) + " lines before it give " + hex8(actual) +
                  " (the file was changed or damaged; retrain or restore it)");
      checked = true;
      continue;
    }
    const std::string name = sectionName(line);
    if (!name.empty()) {
      if (r.has(name)) at(n, "section [" + name + "] appears twice");
      r.sections_.emplace_back(path, name, n);
      current = &r.sections_.back();
      if (raw.count(name)) {
        // "lines N" then N verbatim lines.
        if (!std::getline(in, line)) at(n, "truncated: [" + name + "] has no 'lines' entry");
        ++n;
        if (!line.empty() && line.back() == '\r') line.pop_back();
        const std::vector<std::string> w = splitWords(line);
        long long count = -1;
        if (w.size() == 2 && w[0] == "lines") {
          const auto res = std::from_chars(w[1].data(), w[1].data() + w[1].size(), count);
          if (res.ec != std::errc() || res.ptr != w[1].data() + w[1].size()) count = -1;
        }
        if (count < 0 || count > 10'000'000)
          at(n, "[" + name + "] must start with 'lines <count>', found " + echo(line));
        current->raw_first_line_ = n + 1;
        for (long long i = 0; i < count; ++i) {
          if (!std::getline(in, line))
            at(n, "truncated: [" + name + "] announces " + std::to_string(count) +
                      " lines, file ends after " + std::to_string(i));
          ++n;
          if (!line.empty() && line.back() == '\r') line.pop_back();
          current->raw_lines_.push_back(line);
        }
        current = nullptr;  // nothing but a new section may follow a raw block
      }
      continue;
    }
    if (!current) at(n, "entry outside a section: " + echo(line));
    std::vector<std::string> w = splitWords(line);
    const std::string key = w[0];
    if (current->entries_.count(key))
      at(n, "[" + current->name() + "] key '" + key + "' appears twice");
    ModelSection::Entry e;
    e.values.assign(w.begin() + 1, w.end());
    e.line = n;
    current->entries_.emplace(key, std::move(e));
    current->keys_.push_back(key);
  }
  if (!ended) r.fail("truncated: no [end] line (the file ends at line " + std::to_string(n) + ")");
  r.checksummed_ = checked;
  if (!checked)
    emitNote(path + ": model file version " + std::to_string(r.version_) +
             " has no body CRC, so damage cannot be detected; it loads unchecked (saving it again "
             "with this build's tools adds the CRC)");
  return r;
}

// ---------------------------------------------------------------------------------------------
// ModelFileWriter

ModelFileWriter::ModelFileWriter(std::vector<std::string> comments) {
  body_ = std::string(kModelFileMagic) + " " + std::to_string(kModelFileVersion) + "\n";
  for (const std::string& c : comments) body_ += "# " + c + "\n";
}

void ModelFileWriter::beginSection(const std::string& name) {
  if (!validWord(name) || name.find_first_of("[]") != std::string::npos)
    throw std::invalid_argument("invalid model section name '" + name + "'");
  body_ += "[" + name + "]\n";
}

void ModelFileWriter::add(const std::string& key, const std::vector<std::string>& values) {
  if (!validWord(key) || key.front() == '[' || key.front() == '#')
    throw std::invalid_argument("invalid model key '" + key + "'");
  body_ += key;
  for (const std::string& v : values) {
    if (!validWord(v))
      throw std::invalid_argument("model value for '" + key +
                                  "' must be a non-empty word without spaces");
    body_ += ' ';
    body_ += v;
  }
  body_ += '\n';
}

void ModelFileWriter::addNumber(const std::string& key, double value) { addNumbers(key, {value}); }

void ModelFileWriter::addNumbers(const std::string& key, const std::vector<double>& values) {
  std::vector<std::string> words;
  words.reserve(values.size());
  for (double v : values) {
    if (!std::isfinite(v))
      throw std::invalid_argument("model value for '" + key + "' is not finite");
    words.push_back(formatModelNumber(v));
  }
  add(key, words);
}

void ModelFileWriter::addInteger(const std::string& key, long long value) {
  add(key, std::to_string(value));
}

void ModelFileWriter::addRawSection(const std::string& name, const std::string& text) {
  std::vector<std::string> lines;
  std::istringstream in(text);
  std::string line;
  while (std::getline(in, line)) lines.push_back(line);
  beginSection(name);
  body_ += "lines " + std::to_string(lines.size()) + "\n";
  for (const std::string& l : lines) body_ += l + "\n";
}

std::string ModelFileWriter::text() const {
  return body_ + "[end] crc32 " + hex8(modelFileBodyCrc(body_)) + "\n";
}

void ModelFileWriter::write(const std::string& path) const {
  try {
    writeFileAtomically(path, text());
  } catch (const AtomicWriteError& e) {
    throw ModelFileError(e.what());
  }
}

}  // namespace sign_hand::core
