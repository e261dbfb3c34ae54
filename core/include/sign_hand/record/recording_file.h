// The frame file a recording session appends to: opened once at start-up, it repairs the tail
// of an interrupted append (data/frame_file.h recoverFrameFile: only bytes never acknowledged
// are cut), reads what is already there for resuming, and then appends each accepted sample
// as one committed, fsynced block. Nothing already in the file is ever rewritten.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "sign_hand/data/frame_file.h"
#include "sign_hand/record/record_event.h"
#include "sign_hand/record/recorded_counts.h"

namespace sign_hand::core {

class RecordingFile {
 public:
  // Creates the parent directory if needed. Throws FrameFileError when an existing file cannot
  // be read (no header, a missing column): appending to a file the training tools cannot read
  // would only hide the problem.
  RecordingFile(std::string path, const std::string& subject,
                std::vector<std::string> comments_if_new);

  const std::string& path() const { return path_; }
  const FrameFileRecovery& recovery() const { return recovery_; }
  // Rows the reader dropped or ignored, "file:line: why" (malformed rows, interrupted blocks).
  const std::vector<std::string>& readErrors() const { return read_errors_; }
  std::size_t framesInFile() const { return frames_in_file_; }  // readable frames, all subjects
  const RecordedCounts& counts() const { return counts_; }

  // Appends a kAccepted event's sample; returns once it is on disk. Throws FrameFileError.
  void append(const RecordEvent& accepted);
  std::size_t appendedBlocks() const { return appended_blocks_; }
  std::size_t appendedFrames() const { return appended_frames_; }

 private:
  std::string path_;
  std::vector<std::string> comments_if_new_;
  FrameFileRecovery recovery_;
  std::vector<std::string> read_errors_;
  std::size_t frames_in_file_ = 0;
  RecordedCounts counts_;
  std::size_t appended_blocks_ = 0, appended_frames_ = 0;
};

}  // namespace sign_hand::core
