// What a frame file already holds for one subject, for resuming an interrupted session: the
// recorder counts what is there per (label, position) and asks only for what is missing.
#pragma once

#include <map>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include "sign_hand/frame.h"

namespace sign_hand::core {

struct RecordedGroup {
  int frames = 0;
  std::set<int> samples;  // sample indices present
  int nextSample() const { return samples.empty() ? 0 : *samples.rbegin() + 1; }
};

class RecordedCounts {
 public:
  RecordedCounts() = default;
  // The frames of `subject` in `frames` (other subjects are ignored).
  RecordedCounts(const std::vector<LabelledFrame>& frames, const std::string& subject);

  // An empty group when nothing is recorded for (label, position).
  const RecordedGroup& group(const std::string& label, const std::string& position) const;
  std::size_t groups() const { return groups_.size(); }

 private:
  std::map<std::pair<std::string, std::string>, RecordedGroup> groups_;
};

}  // namespace sign_hand::core
