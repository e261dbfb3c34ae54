#include "sign_hand/classify/model_rows.h"

#include <charconv>
#include <sstream>

namespace sign_hand::core {

std::string formatModelRows(const std::vector<double>& rows, const std::vector<int>& labels,
                            int dimension) {
  std::string text;
  text.reserve(labels.size() * static_cast<std::size_t>(dimension + 1) * 12);
  for (std::size_t i = 0; i < labels.size(); ++i) {
    text += std::to_string(labels[i]);
    for (int d = 0; d < dimension; ++d) {
      text += ' ';
      text += formatModelNumber(rows[i * static_cast<std::size_t>(dimension) + d]);
    }
    text += '\n';
  }
  return text;
}

void parseModelRows(const ModelSection& section, int dimension, int classes,
                    long long expected_rows, std::vector<double>* rows, std::vector<int>* labels) {
  const std::vector<std::string>& lines = section.rawLines();
  if (expected_rows >= 0 && static_cast<long long>(lines.size()) != expected_rows)
    section.fail(section.line(), "holds " + std::to_string(lines.size()) + " rows, expected " +
                                     std::to_string(expected_rows));
  rows->clear();
  labels->clear();
  rows->reserve(lines.size() * static_cast<std::size_t>(dimension));
  labels->reserve(lines.size());
  for (std::size_t i = 0; i < lines.size(); ++i) {
    const int line = section.rawFirstLine() + static_cast<int>(i);
    std::istringstream in(lines[i]);
    std::string word;
    int n = 0;
    while (in >> word) {
      if (n == 0) {
        int label = -1;
        const auto r = std::from_chars(word.data(), word.data() + word.size(), label);
        if (r.ec != std::errc() || r.ptr != word.data() + word.size() || label < 0 ||
            label >= classes)
          section.fail(line, "class index '" + word.substr(0, 20) + "' is not in 0.." +
                                 std::to_string(classes - 1));
        labels->push_back(label);
      } else {
        double v = 0.0;
        if (n > dimension)
          section.fail(line, "row has more than " + std::to_string(dimension) + " values");
        if (!parseModelNumber(word, &v))
          section.fail(line, "value " + std::to_string(n) + " '" + word.substr(0, 20) +
                                 "' is not a finite number");
        rows->push_back(v);
      }
      ++n;
    }
    if (n != dimension + 1)
      section.fail(line, "row needs a class index and " + std::to_string(dimension) +
                             " values, has " + std::to_string(n) + " words");
  }
}

void writeTrainingRows(ModelFileWriter& writer, const std::vector<double>& rows,
                       const std::vector<int>& labels, int dimension) {
  writer.beginSection("training");
  writer.addInteger("samples", static_cast<long long>(labels.size()));
  writer.addRawSection("rows", formatModelRows(rows, labels, dimension));
}

void readTrainingRows(const ModelFileReader& file, int dimension,
                      const std::vector<std::string>& class_names, long long min_samples,
                      int min_per_class, std::vector<double>* rows, std::vector<int>* labels) {
  const int classes = static_cast<int>(class_names.size());
  const long long samples = file.section("training").integer("samples", min_samples, 1LL << 31);
  const ModelSection& raw = file.section("rows");
  parseModelRows(raw, dimension, classes, samples, rows, labels);
  std::vector<int> per_class(classes, 0);
  for (int l : *labels) ++per_class[l];
  for (int c = 0; c < classes; ++c)
    if (per_class[c] < min_per_class)
      raw.fail(raw.line(), (min_per_class == 1 ? std::string("no training row")
                                               : "fewer than " + std::to_string(min_per_class) +
                                                     " training rows") +
                               " for class " + class_names[c]);
}

}  // namespace sign_hand::core
