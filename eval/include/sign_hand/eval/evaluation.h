// Test-set bookkeeping for the tables of thesis 4.6: per-class accuracy (Tables 4.5, 4.9,
// 4.13, 4.15) and the confusion matrix (Tables 4.6, 4.10): rows are the original class,
// columns the predicted one, entries the fraction of the row's samples.
//
// A rejected prediction (confidence below the model's threshold) counts as wrong in the
// accuracy, as a posture the robot did not recognise; it is tallied in its own column.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "sign_hand/classify/prediction.h"

namespace sign_hand::eval {

class ConfusionMatrix {
 public:
  explicit ConfusionMatrix(std::vector<std::string> class_names);

  void add(int truth, const core::Prediction& prediction);
  void add(int truth, int predicted, bool rejected);

  const std::vector<std::string>& classNames() const { return names_; }
  // Over the rows in `rows` (class indices); empty = all classes.
  std::size_t total(const std::vector<int>& rows = {}) const;
  std::size_t rejected(const std::vector<int>& rows = {}) const;
  std::size_t correct(const std::vector<int>& rows = {}) const;             // accepted and right
  double accuracyPercent(const std::vector<int>& rows = {}) const;          // correct / total
  double acceptedAccuracyPercent(const std::vector<int>& rows = {}) const;  // correct / accepted

  std::size_t rowTotal(int truth) const;
  std::size_t rowRejected(int truth) const;
  std::size_t count(int truth, int predicted) const;  // accepted predictions only

  // Per-class table: class, samples, accuracy %, rejected; then the average of the per-class
  // accuracies (the thesis' "Average" row) and the overall accuracy.
  std::string formatAccuracyTable(const std::vector<int>& rows = {}) const;
  // The confusion matrix over `rows`, fractions with 3 decimals, blanks for zero as in the
  // thesis; predictions outside `rows` go to an "other" column, rejections to "rejected".
  std::string formatConfusion(const std::vector<int>& rows = {}) const;

 private:
  std::vector<int> rowsOrAll(const std::vector<int>& rows) const;
  std::vector<std::string> names_;
  std::vector<std::size_t> counts_;    // [truth][predicted], accepted
  std::vector<std::size_t> rejected_;  // [truth]
};

}  // namespace sign_hand::eval
