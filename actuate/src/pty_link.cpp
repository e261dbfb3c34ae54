#include "sign_hand/actuate/pty_link.h"

#include <unistd.h>

#include <cerrno>
#include <climits>
#include <cstring>

namespace sign_hand::actuate {

bool replaceSymlink(const std::string& target, const std::string& link, std::string& error) {
  const std::string tmp = link + ".tmp" + std::to_string(::getpid());
  ::unlink(tmp.c_str());
  if (::symlink(target.c_str(), tmp.c_str()) != 0 || ::rename(tmp.c_str(), link.c_str()) != 0) {
    error = "cannot link " + link + " -> " + target + ": " + std::strerror(errno);
    ::unlink(tmp.c_str());
    return false;
  }
  return true;
}

void removeSymlinkTo(const std::string& link, const std::string& target) {
  char buf[PATH_MAX];
  const ssize_t n = ::readlink(link.c_str(), buf, sizeof(buf) - 1);
  if (n <= 0) return;
  buf[n] = '\0';
  if (target == buf) ::unlink(link.c_str());
}

}  // namespace sign_hand::actuate
