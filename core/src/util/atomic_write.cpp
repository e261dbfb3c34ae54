#include "sign_hand/util/atomic_write.h"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>

namespace sign_hand::core {
namespace {

[[noreturn]] void fail(const std::string& path, const std::string& tmp, const char* what, int err) {
  std::remove(tmp.c_str());
  throw AtomicWriteError(path + ": " + what + ": " + std::strerror(err));
}

}  // namespace

void writeFileAtomically(const std::string& path, std::string_view data) {
  const std::string tmp = path + ".tmp." + std::to_string(::getpid());
  const int fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd < 0) throw AtomicWriteError(path + ": cannot create " + tmp + ": " + std::strerror(errno));
  std::size_t done = 0;
  while (done < data.size()) {
    const ssize_t n = ::write(fd, data.data() + done, data.size() - done);
    if (n < 0) {
      if (errno == EINTR) continue;
      const int err = errno;
      ::close(fd);
      fail(path, tmp, "write failed", err);
    }
    done += static_cast<std::size_t>(n);
  }
  if (::fsync(fd) != 0) {
    const int err = errno;
    ::close(fd);
    fail(path, tmp, "fsync failed", err);
  }
  if (::close(fd) != 0) fail(path, tmp, "close failed", errno);
  if (std::rename(tmp.c_str(), path.c_str()) != 0)
    fail(path, tmp, "cannot rename the temporary file into place", errno);
}

}  // namespace sign_hand::core
