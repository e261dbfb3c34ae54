#include "sign_hand/eval/eval_data.h"

#include <algorithm>
#include <stdexcept>

#include "sign_hand/eval/cross_validation.h"

namespace sign_hand::eval {

EvalData EvalData::fromPostures(core::PostureDataset data) {
  EvalData e;
  e.dynamic = false;
  e.subjects = data.subjects;
  if (e.subjects.size() != data.size()) e.subjects.assign(data.size(), "unknown");
  e.postures = std::move(data);
  return e;
}

EvalData EvalData::fromGestures(core::GestureDataset data, std::vector<std::string> subjects) {
  if (subjects.size() != data.size())
    throw std::invalid_argument("gesture set: " + std::to_string(subjects.size()) +
                                " subjects for " + std::to_string(data.size()) + " samples");
  EvalData e;
  e.dynamic = true;
  e.gestures = std::move(data);
  e.subjects = std::move(subjects);
  return e;
}

EvalData EvalData::subset(const std::vector<std::size_t>& indices) const {
  EvalData e;
  e.dynamic = dynamic;
  if (dynamic)
    e.gestures = subsetGestureDataset(gestures, indices);
  else
    e.postures = subsetPostureDataset(postures, indices);
  e.subjects = subsetOf(subjects, indices);
  return e;
}

EvalData EvalData::selectClasses(const std::vector<std::string>& names, bool allow_missing) const {
  const std::vector<std::string>& all = classNames();
  std::vector<int> remap(all.size(), -1);
  for (std::size_t n = 0; n < names.size(); ++n) {
    const auto it = std::find(all.begin(), all.end(), names[n]);
    if (it == all.end()) {
      if (allow_missing) continue;
      throw std::invalid_argument("class '" + names[n] + "' is not in the data set");
    }
    remap[it - all.begin()] = static_cast<int>(n);
  }
  std::vector<std::size_t> keep;
  for (std::size_t i = 0; i < size(); ++i)
    if (remap[labels()[i]] >= 0) keep.push_back(i);
  EvalData e = subset(keep);
  std::vector<int>& labels_out = e.dynamic ? e.gestures.labels : e.postures.labels;
  for (int& l : labels_out) l = remap[l];
  (e.dynamic ? e.gestures.class_names : e.postures.class_names) = names;
  return e;
}

void EvalData::append(const EvalData& other) {
  if (other.dynamic != dynamic || other.classNames() != classNames() ||
      other.featureName() != featureName())
    throw std::invalid_argument("cannot pool data sets of different kinds, classes or features");
  if (dynamic) {
    for (std::size_t i = 0; i < other.size(); ++i)
      gestures.add(other.gestures.samples[i], other.gestures.labels[i]);
  } else {
    if (other.postures.dimension != postures.dimension)
      throw std::invalid_argument("cannot pool data sets of different feature dimensions");
    for (std::size_t i = 0; i < other.size(); ++i)
      postures.add(other.postures.row(i), other.postures.labels[i], other.postures.subjects[i]);
  }
  subjects.insert(subjects.end(), other.subjects.begin(), other.subjects.end());
}

std::vector<std::size_t> EvalData::classCounts() const {
  std::vector<std::size_t> counts(classNames().size(), 0);
  for (int l : labels()) ++counts[l];
  return counts;
}

}  // namespace sign_hand::eval
