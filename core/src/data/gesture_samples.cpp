#include "sign_hand/data/gesture_samples.h"

#include <algorithm>

namespace sign_hand::core {

std::vector<GestureRecording> groupGestureRecordings(const std::vector<LabelledFrame>& rows) {
  std::vector<GestureRecording> out;
  for (const LabelledFrame& r : rows) {
    if (r.label.empty()) continue;
    if (out.empty() || out.back().subject != r.subject || out.back().label != r.label ||
        out.back().sample != r.sample)
      out.push_back({r.subject, r.label, r.sample, {}});
    out.back().frames.push_back(r.frame);
  }
  return out;
}

std::size_t PreparedGestures::droppedTotal() const {
  std::size_t n = 0;
  for (const auto& [reason, count] : dropped) n += count;
  return n;
}

PreparedGestures prepareGestures(const std::vector<GestureRecording>& recordings,
                                 const std::vector<std::string>& class_names,
                                 const GesturePreprocessOptions& options,
                                 std::size_t max_messages) {
  PreparedGestures p;
  p.data.feature_name = kGestureFeatureName;
  p.data.dimension = kGestureFeatureDimension;
  p.data.class_names = class_names;
  const bool open_classes = class_names.empty();
  auto note = [&](const GestureRecording& r, const std::string& reason, const std::string& why) {
    ++p.dropped[reason];
    if (p.messages.size() < max_messages)
      p.messages.push_back(r.subject + " " + r.label + " #" + std::to_string(r.sample) + ": " +
                           why);
  };
  for (const GestureRecording& r : recordings) {
    ++p.recordings;
    auto it = std::find(p.data.class_names.begin(), p.data.class_names.end(), r.label);
    if (it == p.data.class_names.end()) {
      if (!open_classes) {
        note(r, "unknown_class", "label not among the model's classes");
        continue;
      }
      p.data.class_names.push_back(r.label);
      it = p.data.class_names.end() - 1;
    }
    TimeSeries series;
    const GestureCheck check = preprocessGesture(rawGestureFromFrames(r.frames), options, &series);
    if (!check.ok()) {
      note(r, gestureDropName(check.drop), check.reason);
      continue;
    }
    p.data.add(std::move(series), static_cast<int>(it - p.data.class_names.begin()));
    p.subjects.push_back(r.subject);
  }
  return p;
}

}  // namespace sign_hand::core
