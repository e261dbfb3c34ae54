// Frame files: the project's own recording format, one CSV row per frame
// (column by column in datasets/README.md). The simulator and the recorder write them, the
// training and evaluation tools read them.
//
// Reading never throws for a bad row: the row is dropped, counted, and described with
// "file:line: column 'name': why" so a lab member can find it. A file that cannot be read at
// all (missing, no header, a required column absent) throws FrameFileError.
//
// Appending is crash-safe. Each appendFrameFile call writes one block, in one write() and
// one fsync():
//   #@block-begin <note>
//   <rows>
//   #@block-end rows=<n> crc32=<8 hex digits of the bytes between the two marker lines>
// Both markers are '#' comments, so any reader that skips comments still reads the rows. This
// reader commits a block's rows only at a matching end line; a block that was never ended
// (power loss, kill -9 mid-write) or whose count or checksum does not match is ignored, as is
// a last line without its newline, each with a message in `errors`. Rows outside any block
// (files written whole by writeFrameFile) are read as before. recoverFrameFile() cuts such an
// interrupted tail off, so that the next append continues a clean file.
#pragma once

#include <cstddef>
#include <set>
#include <stdexcept>
#include <string>
#include <vector>

#include "sign_hand/frame.h"

namespace sign_hand::core {

class FrameFileError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct FrameFileReadResult {
  std::vector<LabelledFrame> frames;
  std::size_t rows_read = 0;         // data rows seen (comments and header excluded)
  std::size_t rows_dropped = 0;      // rows rejected as malformed or with unknown labels
  std::size_t rows_uncommitted = 0;  // rows of interrupted or corrupt appended blocks, ignored
  bool torn_last_line = false;       // the file ended in a line without its newline, ignored
  // First max_errors row messages, "file:line: ...", plus (always) one per interrupted block
  // and for a torn last line.
  std::vector<std::string> errors;
};

struct FrameFileReadOptions {
  // If non-empty, rows whose label is not in this set are dropped and reported.
  std::set<std::string> known_labels;
  std::size_t max_errors = 50;  // how many messages to keep (all drops are still counted)
};

// The column names, in the order the writer emits them.
const std::vector<std::string>& frameFileColumns();

FrameFileReadResult readFrameFile(const std::string& path,
                                  const FrameFileReadOptions& options = {});

// Writes a whole file atomically (temporary file + rename), with a header and optional
// '#'-comment lines (provenance: generator, seed, units).
void writeFrameFile(const std::string& path, const std::vector<LabelledFrame>& frames,
                    const std::vector<std::string>& comments = {});

struct FrameAppendOptions {
  std::vector<std::string> comments_if_new;  // '#' lines written above the header of a new file
  std::string note;                          // text on the block's begin line (no newline)
};

// Appends frames as one committed block (see above), creating the file with a header if it is
// absent or empty, and fsyncs the file (and, for a new file, its directory) before returning:
// once it returns, a crash or power loss keeps the whole block; if it does not return, the
// block reads as never written. Throws FrameFileError if the file ends in an incomplete line
// (an earlier interrupted append: call recoverFrameFile first) or cannot be written.
void appendFrameFile(const std::string& path, const std::vector<LabelledFrame>& frames,
                     const FrameAppendOptions& options = {});

// What recoverFrameFile found.
struct FrameFileRecovery {
  bool existed = false;
  std::size_t bytes_removed = 0;  // the interrupted tail cut off (0: the file was clean)
  std::size_t lines_removed = 0;  // complete lines in it (the rest is one torn line)
  std::size_t first_line_removed = 0;
  std::string message;  // "" when clean, else what was removed and why
};

// Truncates an interrupted tail: an incomplete last line, and a block begun but never ended.
// Never touches anything before it. A missing file is left missing (existed = false).
FrameFileRecovery recoverFrameFile(const std::string& path);

// One row as text (no newline); exposed for tests and tools.
std::string formatFrameRow(const LabelledFrame& frame);

}  // namespace sign_hand::core
