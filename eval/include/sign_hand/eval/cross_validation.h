// Index splits for the evaluation protocols (issue 4): which rows train and which test.
//
// - leave-subjects-out: subjects (in natural order, naturalClassOrder) are dealt round-robin
//   into `folds` groups; fold f tests on group f and trains on the rest. Every subject is in
//   exactly one test fold and never in its own fold's training set. folds <= 0 or >= the
//   number of subjects: one subject per fold.
// - stratified k-fold: each class' indices are shuffled with `seed` (std::mt19937, so the
//   split is the same on every platform) and dealt round-robin into the k folds, continuing
//   the deal across classes, so every fold holds each class within one row of its share.
// - subject split: the listed subjects test, everyone else trains.
//
// Folds list indices in ascending order. Throws std::invalid_argument for empty input, k
// outside 2..rows, or a test subject that does not occur.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

namespace sign_hand::core {
struct PostureDataset;
struct GestureDataset;
}  // namespace sign_hand::core

namespace sign_hand::eval {

struct Fold {
  std::vector<std::size_t> train;
  std::vector<std::size_t> test;
};

std::vector<Fold> leaveSubjectsOutFolds(const std::vector<std::string>& subjects, int folds = 0);
std::vector<Fold> stratifiedKFolds(const std::vector<int>& labels, int k, unsigned seed = 1);
Fold subjectSplit(const std::vector<std::string>& subjects,
                  const std::vector<std::string>& test_subjects);

// The distinct subjects, in natural order.
std::vector<std::string> distinctSubjects(const std::vector<std::string>& subjects);

// The rows `indices` of a dataset (in that order), with the same classes and feature.
// Throws std::out_of_range for an index past the end.
core::PostureDataset subsetPostureDataset(const core::PostureDataset& data,
                                          const std::vector<std::size_t>& indices);
core::GestureDataset subsetGestureDataset(const core::GestureDataset& data,
                                          const std::vector<std::size_t>& indices);
// Picks indices of a per-row vector (e.g. PreparedGestures::subjects).
template <typename T>
std::vector<T> subsetOf(const std::vector<T>& values, const std::vector<std::size_t>& indices) {
  std::vector<T> out;
  out.reserve(indices.size());
  for (std::size_t i : indices) out.push_back(values.at(i));
  return out;
}

}  // namespace sign_hand::eval
