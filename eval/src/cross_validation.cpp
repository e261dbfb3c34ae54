#include "sign_hand/eval/cross_validation.h"

#include <algorithm>
#include <map>
#include <random>
#include <set>
#include <stdexcept>

#include "sign_hand/data/posture_dataset.h"
#include "sign_hand/dynamic/gesture_dataset.h"

namespace sign_hand::eval {

std::vector<std::string> distinctSubjects(const std::vector<std::string>& subjects) {
  return core::naturalClassOrder(subjects);
}

std::vector<Fold> leaveSubjectsOutFolds(const std::vector<std::string>& subjects, int folds) {
  if (subjects.empty()) throw std::invalid_argument("leave-subjects-out: no rows");
  const std::vector<std::string> people = distinctSubjects(subjects);
  if (people.size() < 2)
    throw std::invalid_argument("leave-subjects-out: needs at least 2 subjects, the data has " +
                                std::to_string(people.size()));
  const int n = static_cast<int>(people.size());
  if (folds <= 0 || folds > n) folds = n;
  std::map<std::string, int> fold_of;
  for (int i = 0; i < n; ++i) fold_of[people[i]] = i % folds;
  std::vector<Fold> out(folds);
  for (std::size_t row = 0; row < subjects.size(); ++row) {
    const int f = fold_of.at(subjects[row]);
    for (int g = 0; g < folds; ++g) (g == f ? out[g].test : out[g].train).push_back(row);
  }
  return out;
}

std::vector<Fold> stratifiedKFolds(const std::vector<int>& labels, int k, unsigned seed) {
  if (labels.empty()) throw std::invalid_argument("stratified k-fold: no rows");
  if (k < 2 || static_cast<std::size_t>(k) > labels.size())
    throw std::invalid_argument("stratified k-fold: k = " + std::to_string(k) +
                                " must be within 2.." + std::to_string(labels.size()));
  std::map<int, std::vector<std::size_t>> by_class;
  for (std::size_t i = 0; i < labels.size(); ++i) by_class[labels[i]].push_back(i);
  std::mt19937 rng(seed);
  std::vector<int> fold_of(labels.size(), 0);
  int next = 0;  // the deal continues across classes, so fold sizes differ by at most one
  for (auto& [label, rows] : by_class) {
    // Fisher-Yates with the engine's raw output: std::shuffle's distribution is not
    // specified, and the folds must not change between standard libraries.
    for (std::size_t i = rows.size(); i > 1; --i) std::swap(rows[i - 1], rows[rng() % i]);
    for (std::size_t r : rows) {
      fold_of[r] = next;
      next = (next + 1) % k;
    }
  }
  std::vector<Fold> out(k);
  for (std::size_t i = 0; i < labels.size(); ++i)
    for (int g = 0; g < k; ++g) (g == fold_of[i] ? out[g].test : out[g].train).push_back(i);
  return out;
}

Fold subjectSplit(const std::vector<std::string>& subjects,
                  const std::vector<std::string>& test_subjects) {
  if (subjects.empty()) throw std::invalid_argument("subject split: no rows");
  const std::set<std::string> present(subjects.begin(), subjects.end());
  const std::set<std::string> test(test_subjects.begin(), test_subjects.end());
  if (test.empty()) throw std::invalid_argument("subject split: no test subjects given");
  for (const std::string& s : test)
    if (!present.count(s))
      throw std::invalid_argument("subject split: test subject '" + s + "' does not occur");
  Fold f;
  for (std::size_t i = 0; i < subjects.size(); ++i)
    (test.count(subjects[i]) ? f.test : f.train).push_back(i);
  return f;
}

core::PostureDataset subsetPostureDataset(const core::PostureDataset& data,
                                          const std::vector<std::size_t>& indices) {
  core::PostureDataset out;
  out.feature_name = data.feature_name;
  out.feature_units = data.feature_units;
  out.dimension = data.dimension;
  out.class_names = data.class_names;
  out.features.reserve(indices.size() * static_cast<std::size_t>(data.dimension));
  out.labels.reserve(indices.size());
  out.subjects.reserve(indices.size());
  for (std::size_t i : indices) {
    if (i >= data.size())
      throw std::out_of_range("subset: row " + std::to_string(i) + " of " +
                              std::to_string(data.size()));
    out.add(data.row(i), data.labels[i],
            i < data.subjects.size() ? data.subjects[i] : std::string());
  }
  return out;
}

core::GestureDataset subsetGestureDataset(const core::GestureDataset& data,
                                          const std::vector<std::size_t>& indices) {
  core::GestureDataset out;
  out.feature_name = data.feature_name;
  out.dimension = data.dimension;
  out.class_names = data.class_names;
  for (std::size_t i : indices) {
    if (i >= data.size())
      throw std::out_of_range("subset: sample " + std::to_string(i) + " of " +
                              std::to_string(data.size()));
    out.add(data.samples[i], data.labels[i]);
  }
  return out;
}

}  // namespace sign_hand::eval
