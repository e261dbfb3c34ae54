// The model file container: a small line-oriented text format, readable in a text editor and
// diffable in git, that every classifier stores itself in.
//
//   sign_hand_model 2                  <- magic and format version (this is version 2)
//   # comments anywhere
//   [section]                          <- sections, each name once
//   key value value ...                <- entries, each key once per section
//   [libsvm]
//   lines 42                           <- a raw block: "lines N" then N verbatim lines
//   ...
//   [end] crc32 89abcdef               <- required last line: a truncated file lacks it; the
//                                         CRC-32 (zlib) of every byte before this line
//
// Version 1 files end in a bare "[end]": they still load, with a note (setModelFileNoteSink),
// but unchecked. From version 2 the CRC is required and a mismatch is refused, naming the file
// and the [end] line: a changed digit anywhere in the body no longer loads as another model.
//
// Reading validates the structure completely and reports "<file>:<line>: why"; typed
// accessors (number, integer, numbers) reject garbage, NaN and infinities. The reader never
// trusts the file: it is safe on arbitrary bytes.
#pragma once

#include <cstddef>
#include <cstdint>
#include <functional>
#include <map>
#include <stdexcept>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace sign_hand::core {

class ModelFileError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

constexpr const char* kModelFileMagic = "sign_hand_model";
constexpr int kModelFileVersion = 2;        // what the writer writes
constexpr int kModelFileOldestVersion = 1;  // what the reader still reads (no body CRC)

// Where the reader's notes go (a version 1 file loaded without a CRC); the default prints
// "note: ..." on stderr. A node sets its logger, a test may silence it (nullptr). Returns the
// previous sink.
using ModelFileNoteSink = std::function<void(const std::string&)>;
ModelFileNoteSink setModelFileNoteSink(ModelFileNoteSink sink);

class ModelSection {
 public:
  struct Entry {
    std::vector<std::string> values;  // whitespace-separated words after the key
    int line = 0;
  };

  ModelSection(std::string path, std::string name, int line)
      : path_(std::move(path)), name_(std::move(name)), line_(line) {}

  const std::string& name() const { return name_; }
  int line() const { return line_; }
  bool has(const std::string& key) const { return entries_.count(key) != 0; }
  // Keys in the order the file lists them.
  const std::vector<std::string>& keys() const { return keys_; }

  // Typed accessors; each throws ModelFileError naming file, line, section and key.
  const Entry& entry(const std::string& key) const;
  std::string word(const std::string& key) const;                // exactly one word
  std::vector<std::string> words(const std::string& key) const;  // one or more words
  double number(const std::string& key) const;                   // one finite number
  long long integer(const std::string& key, long long min, long long max) const;
  // Exactly `count` finite numbers (count < 0: any number, at least one).
  std::vector<double> numbers(const std::string& key, int count = -1) const;

  // The raw block of a "lines N" section (empty for ordinary sections).
  const std::vector<std::string>& rawLines() const { return raw_lines_; }
  int rawFirstLine() const { return raw_first_line_; }

  // "<file>:<line>: [section] message" as a ModelFileError.
  [[noreturn]] void fail(int line, const std::string& message) const;

 private:
  friend class ModelFileReader;
  std::string path_;
  std::string name_;
  int line_;
  std::map<std::string, Entry> entries_;
  std::vector<std::string> keys_;
  std::vector<std::string> raw_lines_;
  int raw_first_line_ = 0;
};

class ModelFileReader {
 public:
  // Reads and structurally validates a whole file. `raw_sections` names the sections whose
  // body is a raw block ("lines N" + N lines).
  static ModelFileReader read(const std::string& path,
                              const std::vector<std::string>& raw_sections);

  const std::string& path() const { return path_; }
  int version() const { return version_; }
  // The [end] line carried a body CRC and it matched (false only for version 1 files).
  bool checksummed() const { return checksummed_; }
  bool has(const std::string& section) const;
  // Throws ModelFileError "<file>: missing section [name]".
  const ModelSection& section(const std::string& name) const;
  [[noreturn]] void fail(const std::string& message) const;  // "<file>: message"

 private:
  std::string path_;
  int version_ = 0;
  bool checksummed_ = false;
  std::vector<ModelSection> sections_;
};

class ModelFileWriter {
 public:
  explicit ModelFileWriter(std::vector<std::string> comments = {});
  void beginSection(const std::string& name);
  // Words must be non-empty and free of whitespace (checked: std::invalid_argument).
  void add(const std::string& key, const std::vector<std::string>& values);
  void add(const std::string& key, const std::string& value) {
    add(key, std::vector<std::string>{value});
  }
  void addNumber(const std::string& key, double value);
  void addNumbers(const std::string& key, const std::vector<double>& values);
  void addInteger(const std::string& key, long long value);
  // A raw block section: "[name]", "lines N", then the text's lines verbatim.
  void addRawSection(const std::string& name, const std::string& text);
  // Writes atomically (temporary file beside `path`, then rename). Throws ModelFileError.
  void write(const std::string& path) const;
  std::string text() const;

 private:
  std::string body_;
};

// The body CRC of the [end] line: zlib's CRC-32 of `body`, every byte before the [end] line.
std::uint32_t modelFileBodyCrc(std::string_view body);

// Shortest text that reads back to exactly the same double (util/number_text.h).
std::string formatModelNumber(double value);
// Parses a whole word as a finite double, locale-independently; false if it is not one.
bool parseModelNumber(const std::string& word, double* value);

}  // namespace sign_hand::core
