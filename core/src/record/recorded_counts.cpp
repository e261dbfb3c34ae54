#include "sign_hand/record/recorded_counts.h"

namespace sign_hand::core {

RecordedCounts::RecordedCounts(const std::vector<LabelledFrame>& frames,
                               const std::string& subject) {
  for (const LabelledFrame& f : frames) {
    if (f.subject != subject) continue;
    RecordedGroup& g = groups_[{f.label, f.position}];
    ++g.frames;
    g.samples.insert(f.sample);
  }
}

const RecordedGroup& RecordedCounts::group(const std::string& label,
                                           const std::string& position) const {
  static const RecordedGroup kEmpty;
  auto it = groups_.find({label, position});
  return it == groups_.end() ? kEmpty : it->second;
}

}  // namespace sign_hand::core
