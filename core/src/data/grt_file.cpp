#include "sign_hand/data/grt_file.h"

#include "sign_hand/util/regular_file.h"

#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <string_view>

#include "sign_hand/data/posture_dataset.h"
#include "sign_hand/dynamic/gesture_dataset.h"
#include "sign_hand/util/atomic_write.h"
#include "sign_hand/util/number_text.h"

namespace sign_hand::core {
namespace {

// A finite double as GRT's writers give it (an optional leading '+' taken, as model files do).
bool parseFiniteNumber(const std::string& word, double* value) {
  if (word.empty()) return false;
  const std::string_view text = word[0] == '+' ? std::string_view(word).substr(1) : word;
  double v = 0.0;
  if (!parseDouble(text, &v) || !std::isfinite(v)) return false;
  *value = v;
  return true;
}

constexpr const char* kNameTableKey = "sign_hand_class_names:";
constexpr const char* kTimeSeriesMarker = "************TIME_SERIES************";
constexpr long long kMaxCount = 1LL << 31;

std::string echo(const std::string& s) {
  std::string out;
  for (char c : s.substr(0, 80)) {
    const auto u = static_cast<unsigned char>(c);
    out += (u >= 0x20 && u < 0x7f) ? c : '?';
  }
  return "'" + out + (s.size() > 80 ? "...'" : "'");
}

std::string trim(const std::string& s) {
  std::size_t a = 0, b = s.size();
  while (a < b && std::isspace(static_cast<unsigned char>(s[a]))) ++a;
  while (b > a && std::isspace(static_cast<unsigned char>(s[b - 1]))) --b;
  return s.substr(a, b - a);
}

std::vector<std::string> words(const std::string& line) {
  std::vector<std::string> out;
  std::istringstream in(line);
  std::string w;
  while (in >> w) out.push_back(w);
  return out;
}

bool endsWith(const std::string& s, const std::string& suffix) {
  return s.size() >= suffix.size() &&
         s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}

// The lines of a file, read whole; every error names the file and a 1-based line.
class LineReader {
 public:
  explicit LineReader(const std::string& path) : path_(path) {
    if (const std::string problem = regularFileProblem(path); !problem.empty())
      throw GrtFileError(path + ": " + problem);
    std::ifstream in(path, std::ios::binary);
    if (!in) throw GrtFileError(path + ": cannot open file");
    std::string line;
    while (std::getline(in, line)) {
      if (!line.empty() && line.back() == '\r') line.pop_back();
      lines_.push_back(line);
    }
    if (in.bad()) throw GrtFileError(path + ": read error");
  }

  [[noreturn]] void fail(int line, const std::string& why) const {
    throw GrtFileError(path_ + ":" + std::to_string(line) + ": " + why);
  }
  // The next non-blank line; fails "truncated" naming what was expected.
  const std::string& next(const std::string& expecting) {
    while (pos_ < lines_.size() && trim(lines_[pos_]).empty()) ++pos_;
    if (pos_ >= lines_.size())
      fail(static_cast<int>(lines_.size()),
           "truncated: file ends where " + expecting + " was expected");
    return lines_[pos_++];
  }
  bool atEnd() {
    while (pos_ < lines_.size() && trim(lines_[pos_]).empty()) ++pos_;
    return pos_ >= lines_.size();
  }
  int line() const { return static_cast<int>(pos_); }  // of the line last returned by next()
  bool empty() const { return lines_.empty(); }
  const std::vector<std::string>& all() const { return lines_; }

  // "Key: value..." -> the value text (trimmed). `keys` are the accepted spellings.
  std::string keyed(const std::vector<std::string>& keys) {
    const std::string l = trim(next("'" + keys[0] + "'"));
    for (const std::string& k : keys)
      if (l.compare(0, k.size(), k) == 0 &&
          (l.size() == k.size() || std::isspace(static_cast<unsigned char>(l[k.size()]))))
        return trim(l.substr(k.size()));
    fail(line(), "expected '" + keys[0] + "', found " + echo(l));
  }
  long long integer(const std::string& text, long long min, long long max,
                    const std::string& what) const {
    long long v = 0;
    const auto r = std::from_chars(text.data(), text.data() + text.size(), v);
    if (text.empty() || r.ec != std::errc() || r.ptr != text.data() + text.size())
      fail(line(), what + ": " + echo(text) + " is not an integer");
    if (v < min || v > max)
      fail(line(), what + " " + text + " is outside [" + std::to_string(min) + ", " +
                       std::to_string(max) + "]");
    return v;
  }
  double number(const std::string& text, const std::string& what) const {
    double v = 0.0;
    if (!parseFiniteNumber(text, &v))
      fail(line(), what + ": " + echo(text) + " is not a finite number");
    return v;
  }
  unsigned label(const std::string& text) const {
    return static_cast<unsigned>(integer(text, 0, 0xffffffffLL, "class label"));
  }

 private:
  std::string path_;
  std::vector<std::string> lines_;
  std::size_t pos_ = 0;
};

struct Header {
  std::string dataset_name, info_text;
  int dimension = 0;
  long long samples = 0;
  std::vector<GrtClass> classes;
  std::vector<long long> counts;
  std::vector<int> count_lines;
  bool use_external_ranges = false;
  std::vector<GrtRange> ranges;
};

// The header both formats share, up to and including the data key.
Header readHeader(LineReader& r, const std::string& magic,
                  const std::vector<std::string>& samples_keys, bool names_column,
                  const std::vector<std::string>& data_keys) {
  Header h;
  const std::string first = trim(r.next("the header"));
  if (first != magic)
    r.fail(r.line(), "not a GRT file: expected '" + magic + "', found " + echo(first));
  h.dataset_name = r.keyed({"DatasetName:"});
  if (h.dataset_name.empty()) h.dataset_name = kGrtNotSet;
  // GRT reads the info text word by word up to "NumDimensions:", so it may span lines.
  h.info_text = r.keyed({"InfoText:"});
  std::string dims;
  for (;;) {
    const std::string l = trim(r.next("'NumDimensions:'"));
    if (l.compare(0, 14, "NumDimensions:") == 0) {
      dims = trim(l.substr(14));
      break;
    }
    h.info_text += (h.info_text.empty() ? "" : " ") + l;
  }
  h.dimension = static_cast<int>(r.integer(dims, 1, 1 << 20, "NumDimensions"));
  h.samples = r.integer(r.keyed(samples_keys), 0, kMaxCount, samples_keys[0]);
  const int classes =
      static_cast<int>(r.integer(r.keyed({"NumberOfClasses:"}), 0, 1 << 20, "NumberOfClasses"));
  if (!r.keyed({"ClassIDsAndCounters:"}).empty())
    r.fail(r.line(), "'ClassIDsAndCounters:' takes no value on its line");
  std::set<unsigned> seen;
  for (int c = 0; c < classes; ++c) {
    const std::vector<std::string> w =
        words(r.next("a class line (label, count" + std::string(names_column ? ", name)" : ")")));
    if (w.size() < 2 || w.size() > 3)
      r.fail(r.line(), "class line needs a label, a count" +
                           std::string(names_column ? " and a name" : "") + ", has " +
                           std::to_string(w.size()) + " words");
    GrtClass k;
    k.label = r.label(w[0]);
    if (!seen.insert(k.label).second) r.fail(r.line(), "class label " + w[0] + " is listed twice");
    h.counts.push_back(r.integer(w[1], 0, kMaxCount, "class count"));
    h.count_lines.push_back(r.line());
    if (w.size() == 3 && w[2] != kGrtNotSet) k.name = w[2];
    h.classes.push_back(k);
  }
  const long long use = r.integer(r.keyed({"UseExternalRanges:"}), 0, 1, "UseExternalRanges");
  h.use_external_ranges = use != 0;
  if (h.use_external_ranges)
    for (int d = 0; d < h.dimension; ++d) {
      const std::vector<std::string> w = words(r.next("an external range line (min, max)"));
      if (w.size() != 2) r.fail(r.line(), "external range line needs min and max");
      GrtRange range{r.number(w[0], "range min"), r.number(w[1], "range max")};
      if (range.min > range.max) r.fail(r.line(), "range min > max");
      h.ranges.push_back(range);
    }
  const std::string rest = r.keyed(data_keys);
  if (!rest.empty()) r.fail(r.line(), "'" + data_keys[0] + "' takes no value on its line");
  return h;
}

// Checks the header's per-class counts against the labels found.
void checkCounts(const LineReader& r, const Header& h, const std::vector<unsigned>& labels) {
  std::map<unsigned, long long> found;
  for (unsigned l : labels) ++found[l];
  for (std::size_t c = 0; c < h.classes.size(); ++c) {
    const long long n = found.count(h.classes[c].label) ? found[h.classes[c].label] : 0;
    if (n != h.counts[c])
      r.fail(h.count_lines[c], "class " + std::to_string(h.classes[c].label) + " announces " +
                                   std::to_string(h.counts[c]) + " samples, the data holds " +
                                   std::to_string(n));
  }
}

int classIndex(const std::vector<GrtClass>& classes, unsigned label) {
  for (std::size_t i = 0; i < classes.size(); ++i)
    if (classes[i].label == label) return static_cast<int>(i);
  return -1;
}

std::string oneWord(std::string s) {
  s = trim(s);
  for (char& c : s)
    if (std::isspace(static_cast<unsigned char>(c))) c = '_';
  return s.empty() ? kGrtNotSet : s;
}

std::string oneLine(std::string s) {
  for (char& c : s)
    if (c == '\n' || c == '\r') c = ' ';
  return trim(s);
}

// Writes `text` atomically (temporary file + rename).
void writeText(const std::string& path, const std::string& text) {
  try {
    writeFileAtomically(path, text);
  } catch (const AtomicWriteError& e) {
    throw GrtFileError(e.what());
  }
}

void checkClasses(const std::vector<GrtClass>& classes, const std::vector<unsigned>& labels,
                  const char* who) {
  std::set<unsigned> table;
  for (const GrtClass& c : classes) {
    if (!table.insert(c.label).second)
      throw std::invalid_argument(std::string(who) + ": class label " + std::to_string(c.label) +
                                  " listed twice");
    for (char ch : c.name)
      if (std::isspace(static_cast<unsigned char>(ch)))
        throw std::invalid_argument(std::string(who) + ": class name '" + c.name +
                                    "' contains whitespace");
  }
  for (unsigned l : labels)
    if (!table.count(l))
      throw std::invalid_argument(std::string(who) + ": label " + std::to_string(l) +
                                  " is not in the class table");
}

void checkRanges(bool use, const std::vector<GrtRange>& ranges, int dim, const char* who) {
  if (!use) return;
  if (static_cast<int>(ranges.size()) != dim)
    throw std::invalid_argument(std::string(who) + ": external ranges need one per dimension");
  for (const GrtRange& r : ranges)
    if (!std::isfinite(r.min) || !std::isfinite(r.max) || r.min > r.max)
      throw std::invalid_argument(std::string(who) + ": external range needs finite min <= max");
}

std::string headerText(const char* magic, const std::string& name, const std::string& info, int dim,
                       const char* samples_key, std::size_t samples,
                       const std::vector<GrtClass>& classes, const std::vector<unsigned>& labels,
                       bool names_column, bool use_ranges, const std::vector<GrtRange>& ranges,
                       const char* data_key) {
  std::map<unsigned, std::size_t> counts;
  for (unsigned l : labels) ++counts[l];
  std::string t = std::string(magic) + "\n";
  t += "DatasetName: " + oneWord(name) + "\n";
  t += "InfoText: " + oneLine(info) + "\n";
  t += "NumDimensions: " + std::to_string(dim) + "\n";
  t += std::string(samples_key) + " " + std::to_string(samples) + "\n";
  t += "NumberOfClasses: " + std::to_string(classes.size()) + "\n";
  t += "ClassIDsAndCounters: \n";
  for (const GrtClass& c : classes) {
    t += std::to_string(c.label) + "\t" + std::to_string(counts[c.label]);
    if (names_column) t += "\t" + (c.name.empty() ? std::string(kGrtNotSet) : c.name);
    t += "\n";
  }
  t += std::string("UseExternalRanges: ") + (use_ranges ? "1" : "0") + "\n";
  if (use_ranges)
    for (const GrtRange& r : ranges) t += formatDouble(r.min) + "\t" + formatDouble(r.max) + "\n";
  t += std::string(data_key) + "\n";
  return t;
}

void appendValues(std::string* t, const double* v, int n, char sep) {
  for (int j = 0; j < n; ++j) {
    if (j) *t += sep;
    if (!std::isfinite(v[j])) throw std::invalid_argument("GRT writer: non-finite value");
    *t += formatDouble(v[j]);
  }
}

std::vector<std::string> csvFields(const std::string& line) {
  std::vector<std::string> out;
  std::stringstream in(line);
  std::string f;
  while (std::getline(in, f, ',')) out.push_back(trim(f));
  if (!line.empty() && line.back() == ',') out.push_back("");
  return out;
}

// Classes for CSV data (no class table): every label found, ascending, no names.
std::vector<GrtClass> classesOf(const std::vector<unsigned>& labels) {
  std::set<unsigned> s(labels.begin(), labels.end());
  std::vector<GrtClass> out;
  for (unsigned l : s) out.push_back(GrtClass{l, ""});
  return out;
}

std::vector<std::string> checkedNames(const std::vector<GrtClass>& classes) {
  const std::vector<std::string> names = grtClassNames(classes);
  std::set<std::string> seen;
  for (const std::string& n : names) {
    if (!seen.insert(n).second)
      throw std::invalid_argument("GRT data: class name '" + n + "' is used by two labels");
    for (char c : n)
      if (std::isspace(static_cast<unsigned char>(c)))
        throw std::invalid_argument("GRT data: class name '" + n + "' contains whitespace");
  }
  return names;
}

}  // namespace

std::vector<std::string> grtClassNames(const std::vector<GrtClass>& classes) {
  std::vector<std::string> out;
  for (const GrtClass& c : classes)
    out.push_back(c.name.empty() ? std::to_string(c.label) : c.name);
  return out;
}

// ---------------------------------------------------------------------------------------------
// Classification data

GrtClassificationData readGrtClassificationFile(const std::string& path) {
  LineReader r(path);
  if (r.empty()) throw GrtFileError(path + ": empty file (not a GRT data file)");
  const Header h =
      readHeader(r, kGrtClassificationHeader, {"TotalNumExamples:", "TotalNumTrainingExamples:"},
                 true, {"Data:", "LabelledTrainingData:"});
  GrtClassificationData d;
  d.dataset_name = h.dataset_name;
  d.info_text = h.info_text;
  d.dimension = h.dimension;
  d.classes = h.classes;
  d.use_external_ranges = h.use_external_ranges;
  d.external_ranges = h.ranges;
  d.labels.reserve(static_cast<std::size_t>(h.samples));
  d.features.reserve(static_cast<std::size_t>(h.samples) * h.dimension);
  for (long long i = 0; i < h.samples; ++i) {
    if (r.atEnd())
      r.fail(static_cast<int>(r.all().size()), "truncated: " + std::to_string(h.samples) +
                                                   " samples announced, the file ends after " +
                                                   std::to_string(i));
    const std::vector<std::string> w = words(r.next("a data row"));
    if (static_cast<int>(w.size()) != h.dimension + 1)
      r.fail(r.line(), "data row needs a label and " + std::to_string(h.dimension) +
                           " values, has " + std::to_string(w.size()) + " words");
    const unsigned label = r.label(w[0]);
    if (classIndex(d.classes, label) < 0)
      r.fail(r.line(), "class label " + w[0] + " is not in ClassIDsAndCounters");
    d.labels.push_back(label);
    for (int j = 0; j < h.dimension; ++j)
      d.features.push_back(r.number(w[j + 1], "value " + std::to_string(j + 1)));
  }
  if (!r.atEnd()) {
    r.next("");
    r.fail(r.line(), "more data rows than TotalNumExamples (" + std::to_string(h.samples) + ")");
  }
  checkCounts(r, h, d.labels);
  return d;
}

void writeGrtClassificationFile(const std::string& path, const GrtClassificationData& d) {
  if (d.dimension < 1) throw std::invalid_argument("GRT writer: dimension must be >= 1");
  if (d.features.size() != d.labels.size() * static_cast<std::size_t>(d.dimension))
    throw std::invalid_argument("GRT writer: feature matrix size != samples x dimension");
  checkClasses(d.classes, d.labels, "GRT writer");
  checkRanges(d.use_external_ranges, d.external_ranges, d.dimension, "GRT writer");
  std::string t = headerText(kGrtClassificationHeader, d.dataset_name, d.info_text, d.dimension,
                             "TotalNumExamples:", d.size(), d.classes, d.labels, true,
                             d.use_external_ranges, d.external_ranges, "Data:");
  for (std::size_t i = 0; i < d.size(); ++i) {
    t += std::to_string(d.labels[i]) + "\t";
    appendValues(&t, d.features.data() + i * d.dimension, d.dimension, '\t');
    t += "\n";
  }
  writeText(path, t);
}

GrtClassificationData readGrtClassificationCsv(const std::string& path) {
  LineReader r(path);
  GrtClassificationData d;
  int line = 0;
  for (const std::string& raw : r.all()) {
    ++line;
    if (trim(raw).empty()) continue;
    const std::vector<std::string> f = csvFields(raw);
    if (d.dimension == 0) {
      if (f.size() < 2)
        r.fail(line, "a row needs a label and at least one value, has " + std::to_string(f.size()) +
                         " fields");
      d.dimension = static_cast<int>(f.size()) - 1;
    }
    if (static_cast<int>(f.size()) != d.dimension + 1)
      r.fail(line, "row has " + std::to_string(f.size()) + " fields, the first row " +
                       std::to_string(d.dimension + 1));
    unsigned label = 0;
    {
      long long v = 0;
      const auto res = std::from_chars(f[0].data(), f[0].data() + f[0].size(), v);
      if (f[0].empty() || res.ec != std::errc() || res.ptr != f[0].data() + f[0].size() || v < 0 ||
          v > 0xffffffffLL)
        r.fail(line, "class label " + echo(f[0]) + " is not an unsigned integer");
      label = static_cast<unsigned>(v);
    }
    d.labels.push_back(label);
    for (int j = 0; j < d.dimension; ++j) {
      double v = 0.0;
      if (!parseFiniteNumber(f[j + 1], &v))
        r.fail(line, "value " + std::to_string(j + 1) + ": " + echo(f[j + 1]) +
                         " is not a finite number");
      d.features.push_back(v);
    }
  }
  if (d.labels.empty()) throw GrtFileError(path + ": no data rows");
  d.classes = classesOf(d.labels);
  return d;
}

void writeGrtClassificationCsv(const std::string& path, const GrtClassificationData& d) {
  if (d.dimension < 1) throw std::invalid_argument("GRT CSV writer: dimension must be >= 1");
  if (d.features.size() != d.labels.size() * static_cast<std::size_t>(d.dimension))
    throw std::invalid_argument("GRT CSV writer: feature matrix size != samples x dimension");
  std::string t;
  for (std::size_t i = 0; i < d.size(); ++i) {
    t += std::to_string(d.labels[i]) + ",";
    appendValues(&t, d.features.data() + i * d.dimension, d.dimension, ',');
    t += "\n";
  }
  writeText(path, t);
}

// ---------------------------------------------------------------------------------------------
// Time-series data

GrtTimeSeriesData readGrtTimeSeriesFile(const std::string& path) {
  LineReader r(path);
  if (r.empty()) throw GrtFileError(path + ": empty file (not a GRT data file)");
  const Header h =
      readHeader(r, kGrtTimeSeriesHeader, {"TotalNumTrainingExamples:", "TotalNumExamples:"}, false,
                 {"LabelledTimeSeriesTrainingData:"});
  GrtTimeSeriesData d;
  d.dataset_name = h.dataset_name;
  d.dimension = h.dimension;
  d.classes = h.classes;
  d.use_external_ranges = h.use_external_ranges;
  d.external_ranges = h.ranges;
  // Our name table, if this file was written by us: "<label>=<name>" words after the key.
  d.info_text = h.info_text;
  const std::size_t at = d.info_text.find(kNameTableKey);
  if (at != std::string::npos) {
    for (const std::string& w : words(d.info_text.substr(at + std::string(kNameTableKey).size()))) {
      const std::size_t eq = w.find('=');
      if (eq == std::string::npos || eq == 0 || eq + 1 == w.size()) continue;
      unsigned long long label = 0;
      const auto res = std::from_chars(w.data(), w.data() + eq, label);
      if (res.ec != std::errc() || res.ptr != w.data() + eq) continue;
      const int c = classIndex(d.classes, static_cast<unsigned>(label));
      if (c >= 0 && d.classes[c].name.empty()) d.classes[c].name = w.substr(eq + 1);
    }
    d.info_text = trim(d.info_text.substr(0, at));
  }
  for (long long x = 0; x < h.samples; ++x) {
    if (r.atEnd())
      r.fail(static_cast<int>(r.all().size()), "truncated: " + std::to_string(h.samples) +
                                                   " time series announced, the file ends after " +
                                                   std::to_string(x));
    const std::string marker = trim(r.next(kTimeSeriesMarker));
    if (marker != kTimeSeriesMarker)
      r.fail(r.line(), std::string("expected '") + kTimeSeriesMarker + "', found " + echo(marker));
    const unsigned label = r.label(r.keyed({"ClassID:"}));
    if (classIndex(d.classes, label) < 0)
      r.fail(r.line(), "class label " + std::to_string(label) + " is not in ClassIDsAndCounters");
    const int length =
        static_cast<int>(r.integer(r.keyed({"TimeSeriesLength:"}), 0, 1 << 24, "TimeSeriesLength"));
    if (!r.keyed({"TimeSeriesData:"}).empty())
      r.fail(r.line(), "'TimeSeriesData:' takes no value on its line");
    TimeSeries s(length, d.dimension);
    for (int t = 0; t < length; ++t) {
      const std::vector<std::string> w = words(
          r.next("time series row " + std::to_string(t + 1) + " of " + std::to_string(length)));
      if (static_cast<int>(w.size()) != d.dimension)
        r.fail(r.line(), "time series row needs " + std::to_string(d.dimension) + " values, has " +
                             std::to_string(w.size()) +
                             (w.size() == 1 && w[0] == kTimeSeriesMarker
                                  ? " (the series is shorter than its TimeSeriesLength)"
                                  : ""));
      for (int j = 0; j < d.dimension; ++j)
        s.frame(t)[j] = r.number(w[j], "value " + std::to_string(j + 1));
    }
    d.labels.push_back(label);
    d.samples.push_back(std::move(s));
  }
  if (!r.atEnd()) {
    r.next("");
    r.fail(r.line(), "more data than TotalNumTrainingExamples (" + std::to_string(h.samples) +
                         ") time series of the announced lengths");
  }
  checkCounts(r, h, d.labels);
  return d;
}

void writeGrtTimeSeriesFile(const std::string& path, const GrtTimeSeriesData& d) {
  if (d.dimension < 1) throw std::invalid_argument("GRT writer: dimension must be >= 1");
  if (d.samples.size() != d.labels.size())
    throw std::invalid_argument("GRT writer: one label per time series needed");
  for (const TimeSeries& s : d.samples)
    if (s.dims != d.dimension && !s.empty())
      throw std::invalid_argument("GRT writer: a time series is not " +
                                  std::to_string(d.dimension) + " wide");
  checkClasses(d.classes, d.labels, "GRT writer");
  checkRanges(d.use_external_ranges, d.external_ranges, d.dimension, "GRT writer");
  std::string info = oneLine(d.info_text);
  std::string table;
  for (const GrtClass& c : d.classes)
    if (!c.name.empty()) table += " " + std::to_string(c.label) + "=" + c.name;
  if (!table.empty()) info += (info.empty() ? "" : " ") + std::string(kNameTableKey) + table;
  std::string t =
      headerText(kGrtTimeSeriesHeader, d.dataset_name, info, d.dimension,
                 "TotalNumTrainingExamples:", d.size(), d.classes, d.labels, false,
                 d.use_external_ranges, d.external_ranges, "LabelledTimeSeriesTrainingData:");
  for (std::size_t x = 0; x < d.size(); ++x) {
    const TimeSeries& s = d.samples[x];
    t += std::string(kTimeSeriesMarker) + "\n";
    t += "ClassID: " + std::to_string(d.labels[x]) + "\n";
    t += "TimeSeriesLength: " + std::to_string(s.length()) + "\n";
    t += "TimeSeriesData: \n";
    for (int i = 0; i < s.length(); ++i) {
      appendValues(&t, s.frame(i), d.dimension, '\t');
      t += "\n";
    }
  }
  writeText(path, t);
}

GrtTimeSeriesData readGrtTimeSeriesCsv(const std::string& path) {
  LineReader r(path);
  GrtTimeSeriesData d;
  int line = 0;
  bool have = false;
  long long last_index = 0;
  std::vector<double> frame;
  for (const std::string& raw : r.all()) {
    ++line;
    if (trim(raw).empty()) continue;
    const std::vector<std::string> f = csvFields(raw);
    if (d.dimension == 0) {
      if (f.size() < 3)
        r.fail(line, "a row needs a sample index, a label and at least one value, has " +
                         std::to_string(f.size()) + " fields");
      d.dimension = static_cast<int>(f.size()) - 2;
    }
    if (static_cast<int>(f.size()) != d.dimension + 2)
      r.fail(line, "row has " + std::to_string(f.size()) + " fields, the first row " +
                       std::to_string(d.dimension + 2));
    long long values[2] = {0, 0};
    for (int k = 0; k < 2; ++k) {
      const auto res = std::from_chars(f[k].data(), f[k].data() + f[k].size(), values[k]);
      if (f[k].empty() || res.ec != std::errc() || res.ptr != f[k].data() + f[k].size() ||
          values[k] < 0 || values[k] > 0xffffffffLL)
        r.fail(line, std::string(k == 0 ? "sample index " : "class label ") + echo(f[k]) +
                         " is not an unsigned integer");
    }
    frame.assign(d.dimension, 0.0);
    for (int j = 0; j < d.dimension; ++j)
      if (!parseFiniteNumber(f[j + 2], &frame[j]))
        r.fail(line, "value " + std::to_string(j + 1) + ": " + echo(f[j + 2]) +
                         " is not a finite number");
    const unsigned label = static_cast<unsigned>(values[1]);
    if (!have || values[0] != last_index) {
      d.samples.emplace_back(0, d.dimension);
      d.labels.push_back(label);
      have = true;
      last_index = values[0];
    } else if (d.labels.back() != label) {
      r.fail(line, "class label changes within sample " + f[0]);
    }
    d.samples.back().append(frame.data());
  }
  if (d.samples.empty()) throw GrtFileError(path + ": no data rows");
  d.classes = classesOf(d.labels);
  return d;
}

void writeGrtTimeSeriesCsv(const std::string& path, const GrtTimeSeriesData& d) {
  if (d.dimension < 1) throw std::invalid_argument("GRT CSV writer: dimension must be >= 1");
  if (d.samples.size() != d.labels.size())
    throw std::invalid_argument("GRT CSV writer: one label per time series needed");
  std::string t;
  for (std::size_t x = 0; x < d.size(); ++x) {
    const TimeSeries& s = d.samples[x];
    if (s.dims != d.dimension && !s.empty())
      throw std::invalid_argument("GRT CSV writer: a time series is not " +
                                  std::to_string(d.dimension) + " wide");
    for (int i = 0; i < s.length(); ++i) {
      t += std::to_string(x + 1) + "," + std::to_string(d.labels[x]) + ",";
      appendValues(&t, s.frame(i), d.dimension, ',');
      t += "\n";
    }
  }
  writeText(path, t);
}

GrtClassificationData loadGrtClassification(const std::string& path) {
  return endsWith(path, ".csv") ? readGrtClassificationCsv(path) : readGrtClassificationFile(path);
}
void saveGrtClassification(const std::string& path, const GrtClassificationData& data) {
  if (endsWith(path, ".csv"))
    writeGrtClassificationCsv(path, data);
  else
    writeGrtClassificationFile(path, data);
}
GrtTimeSeriesData loadGrtTimeSeries(const std::string& path) {
  return endsWith(path, ".csv") ? readGrtTimeSeriesCsv(path) : readGrtTimeSeriesFile(path);
}
void saveGrtTimeSeries(const std::string& path, const GrtTimeSeriesData& data) {
  if (endsWith(path, ".csv"))
    writeGrtTimeSeriesCsv(path, data);
  else
    writeGrtTimeSeriesFile(path, data);
}

// ---------------------------------------------------------------------------------------------
// Conversions

PostureDataset toPostureDataset(const GrtClassificationData& d, const std::string& feature_name) {
  PostureDataset out;
  out.feature_name = feature_name;
  out.feature_units = "unknown";
  out.dimension = d.dimension;
  out.class_names = checkedNames(d.classes);
  out.features = d.features;
  out.labels.reserve(d.size());
  for (unsigned l : d.labels) {
    const int c = classIndex(d.classes, l);
    if (c < 0)
      throw std::invalid_argument("GRT data: label " + std::to_string(l) +
                                  " is not in the class table");
    out.labels.push_back(c);
  }
  out.subjects.assign(d.size(), "grt");
  return out;
}

GrtClassificationData fromPostureDataset(const PostureDataset& data,
                                         const std::string& dataset_name,
                                         const std::string& info_text) {
  GrtClassificationData d;
  d.dataset_name = oneWord(dataset_name);
  d.info_text = oneLine(info_text);
  d.dimension = data.dimension;
  for (std::size_t c = 0; c < data.class_names.size(); ++c)
    d.classes.push_back(GrtClass{static_cast<unsigned>(c + 1), data.class_names[c]});
  d.features = data.features;
  for (int l : data.labels) d.labels.push_back(static_cast<unsigned>(l + 1));
  return d;
}

GestureDataset toGestureDataset(const GrtTimeSeriesData& d, const std::string& feature_name) {
  GestureDataset out;
  out.feature_name = feature_name;
  out.dimension = d.dimension;
  out.class_names = checkedNames(d.classes);
  for (std::size_t x = 0; x < d.size(); ++x) {
    const int c = classIndex(d.classes, d.labels[x]);
    if (c < 0)
      throw std::invalid_argument("GRT data: label " + std::to_string(d.labels[x]) +
                                  " is not in the class table");
    out.add(d.samples[x], c);
  }
  return out;
}

GrtTimeSeriesData fromGestureDataset(const GestureDataset& data, const std::string& dataset_name,
                                     const std::string& info_text) {
  GrtTimeSeriesData d;
  d.dataset_name = oneWord(dataset_name);
  d.info_text = oneLine(info_text);
  d.dimension = data.dimension;
  for (std::size_t c = 0; c < data.class_names.size(); ++c)
    d.classes.push_back(GrtClass{static_cast<unsigned>(c + 1), data.class_names[c]});
  d.samples = data.samples;
  for (int l : data.labels) d.labels.push_back(static_cast<unsigned>(l + 1));
  return d;
}

}  // namespace sign_hand::core
