// Replay of a recording held in memory: a rosbag (HandFrame messages on a topic, plus
// /ground_truth if present) or a frame file (datasets/README.md). Loaded whole at start-up, so
// playback never waits on the disk; a 1-minute session is a few MB.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "frame_source.h"

namespace sign_hand {

class RecordedSource : public FrameSource {
 public:
  // Throws std::runtime_error naming the file if it cannot be read or holds no frames.
  static std::unique_ptr<RecordedSource> fromBag(const std::string& path,
                                                 const std::string& frame_topic,
                                                 const std::string& truth_topic);
  static std::unique_ptr<RecordedSource> fromFrameFile(const std::string& path);

  std::string describe() const override { return description_; }
  std::optional<SourceEvent> next(double timeout_s) override;
  bool finished() const override { return cursor_ >= events_.size(); }
  bool needsPacing() const override { return true; }
  bool rewind() override {
    cursor_ = 0;
    return true;
  }
  std::size_t size() const { return events_.size(); }
  // Rows the frame-file reader dropped, with file:line messages (the first few).
  std::size_t droppedRows() const { return dropped_rows_; }
  const std::vector<std::string>& loadErrors() const { return load_errors_; }

 private:
  std::vector<SourceEvent> events_;
  std::size_t cursor_ = 0;
  std::string description_;
  std::size_t dropped_rows_ = 0;
  std::vector<std::string> load_errors_;
};

}  // namespace sign_hand
