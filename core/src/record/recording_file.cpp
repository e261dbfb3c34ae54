#include "sign_hand/record/recording_file.h"

#include <filesystem>
#include <system_error>

namespace sign_hand::core {

RecordingFile::RecordingFile(std::string path, const std::string& subject,
                             std::vector<std::string> comments_if_new)
    : path_(std::move(path)), comments_if_new_(std::move(comments_if_new)) {
  if (path_.empty()) throw FrameFileError("recording file: no path given");
  const std::filesystem::path parent = std::filesystem::path(path_).parent_path();
  std::error_code ec;
  if (!parent.empty()) std::filesystem::create_directories(parent, ec);
  if (ec) throw FrameFileError(parent.string() + ": cannot create the directory: " + ec.message());

  recovery_ = recoverFrameFile(path_);
  if (!recovery_.existed || std::filesystem::file_size(path_) == 0) return;  // a new file
  FrameFileReadResult r = readFrameFile(path_);
  read_errors_ = std::move(r.errors);
  frames_in_file_ = r.frames.size();
  counts_ = RecordedCounts(r.frames, subject);
}

void RecordingFile::append(const RecordEvent& accepted) {
  if (accepted.kind != RecordEventKind::kAccepted || accepted.sample.empty())
    throw FrameFileError(path_ + ": only an accepted, non-empty sample can be appended");
  FrameAppendOptions options;
  options.comments_if_new = comments_if_new_;
  options.note = accepted.note;
  appendFrameFile(path_, accepted.sample, options);
  ++appended_blocks_;
  appended_frames_ += accepted.sample.size();
}

}  // namespace sign_hand::core
