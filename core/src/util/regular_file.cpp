#include "sign_hand/util/regular_file.h"

#include <sys/stat.h>

#include <cerrno>
#include <cstring>

namespace sign_hand::core {

std::string regularFileProblem(const std::string& path, std::uintmax_t* size) {
  struct stat st {};
  if (::stat(path.c_str(), &st) != 0) {
    if (errno == ENOENT) return "does not exist";
    return std::string("cannot be read: ") + std::strerror(errno);
  }
  if (S_ISREG(st.st_mode)) {
    if (size) *size = static_cast<std::uintmax_t>(st.st_size);
    return "";
  }
  if (S_ISDIR(st.st_mode)) return "is a directory, not a file";
  if (S_ISFIFO(st.st_mode)) return "is a FIFO (named pipe), not a file";
  if (S_ISCHR(st.st_mode) || S_ISBLK(st.st_mode)) return "is a device, not a file";
  if (S_ISSOCK(st.st_mode)) return "is a socket, not a file";
  return "is not a regular file";
}

}  // namespace sign_hand::core
