// Model and data files are read only when they are regular files: a FIFO given as a model
// path would block open() (and the node with it) until a writer appears, a device never ends,
// and a directory "opens" on some libraries with a nonsense size (issue 15). stat() never
// blocks, so the check comes before any open.
#pragma once

#include <cstdint>
#include <string>

namespace sign_hand::core {

// "" when `path` is a regular file (following symlinks), with its size in *size if given;
// otherwise what it is instead: "does not exist", "is a directory", "is a FIFO (named pipe),
// not a file", "is a device, not a file", ... (never naming the path: callers do).
std::string regularFileProblem(const std::string& path, std::uintmax_t* size = nullptr);

}  // namespace sign_hand::core
