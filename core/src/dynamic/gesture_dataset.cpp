#include "sign_hand/dynamic/gesture_dataset.h"

#include <set>
#include <stdexcept>

namespace sign_hand::core {

void GestureDataset::add(TimeSeries sample, int label) {
  samples.push_back(std::move(sample));
  labels.push_back(label);
}

std::vector<int> GestureDataset::classCounts() const {
  std::vector<int> counts(class_names.size(), 0);
  for (int l : labels)
    if (l >= 0 && l < static_cast<int>(counts.size())) ++counts[l];
  return counts;
}

std::vector<int> GestureDataset::classSamples(int label) const {
  std::vector<int> out;
  for (std::size_t i = 0; i < labels.size(); ++i)
    if (labels[i] == label) out.push_back(static_cast<int>(i));
  return out;
}

void checkGestureDataset(const GestureDataset& data, const std::string& who, int min_per_class) {
  auto fail = [&who](const std::string& m) {
    throw std::invalid_argument(who + " training: " + m);
  };
  if (data.samples.empty()) fail("the dataset is empty");
  if (data.labels.size() != data.samples.size()) fail("labels and samples differ in number");
  const int classes = static_cast<int>(data.class_names.size());
  if (classes < 2 || classes > kMaxGestureClasses)
    fail(std::to_string(classes) + " classes; 2.." + std::to_string(kMaxGestureClasses) +
         " supported");
  if (std::set<std::string>(data.class_names.begin(), data.class_names.end()).size() !=
      data.class_names.size())
    fail("a class name is listed twice");
  for (const std::string& n : data.class_names)
    if (n.empty() || n.find_first_of(" \t\r\n") != std::string::npos)
      fail("class name '" + n + "' is empty or has spaces");
  if (data.dimension <= 0) fail("feature dimension must be positive");
  for (std::size_t i = 0; i < data.samples.size(); ++i) {
    const TimeSeries& s = data.samples[i];
    const std::string where = "sample " + std::to_string(i);
    if (data.labels[i] < 0 || data.labels[i] >= classes) fail(where + ": label index out of range");
    if (s.dims != data.dimension)
      fail(where + ": " + std::to_string(s.dims) + " values per frame, expected " +
           std::to_string(data.dimension));
    if (s.length() == 0 || s.data.size() % static_cast<std::size_t>(s.dims) != 0)
      fail(where + ": empty or ragged");
    if (!s.finite()) fail(where + ": non-finite value");
  }
  const std::vector<int> counts = data.classCounts();
  for (int c = 0; c < classes; ++c)
    if (counts[c] < min_per_class)
      fail("class '" + data.class_names[c] + "' has " + std::to_string(counts[c]) +
           " samples, needs at least " + std::to_string(min_per_class));
}

}  // namespace sign_hand::core
