// Frame files: the project's own recording format, one CSV row per frame
// (column by column in datasets/README.md). The simulator and the recorder write them, the
// training and evaluation tools read them.
//
// Reading never throws for a bad row: the row is dropped, counted, and described with
// "file:line: column 'name': why" so a lab member can find it. A file that cannot be read at
// all (missing, no header, a required column absent) throws FrameFileError.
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
  std::size_t rows_read = 0;               // data rows seen (comments and header excluded)
  std::size_t rows_dropped = 0;            // rows rejected as malformed or with unknown labels
  std::vector<std::string> errors;         // first max_errors messages, "file:line: ..."
};

struct FrameFileReadOptions {
  // If non-empty, rows whose label is not in this set are dropped and reported.
  std::set<std::string> known_labels;
  std::size_t max_errors = 50;  // how many messages to keep (all drops are still counted)
};

// The column names, in the order the writer emits them.
const std::vector<std::string>& frameFileColumns();

FrameFileReadResult readFrameFile(const std::string& path, const FrameFileReadOptions& options = {});

// Writes a whole file atomically (temporary file + rename), with a header and optional
// '#'-comment lines (provenance: generator, seed, units).
void writeFrameFile(const std::string& path, const std::vector<LabelledFrame>& frames,
                    const std::vector<std::string>& comments = {});

// Appends frames to a file (creating it with a header if absent) and fsyncs before returning,
// so a crash or power loss keeps every row that this call returned for.
void appendFrameFile(const std::string& path, const std::vector<LabelledFrame>& frames);

// One row as text (no newline); exposed for tests and tools.
std::string formatFrameRow(const LabelledFrame& frame);

}  // namespace sign_hand::core
