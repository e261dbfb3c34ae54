#include "sign_hand/actuate/fd_io.h"

#include <poll.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

namespace sign_hand::actuate {
namespace {

using Clock = std::chrono::steady_clock;

int remainingMs(Clock::time_point deadline) {
  const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(deadline - Clock::now());
  return left.count() > 0 ? static_cast<int>(left.count()) : 0;
}

IoResult failure(int err, const char* what) {
  IoResult r;
  r.status = isDisconnectErrno(err) ? IoStatus::kDisconnected : IoStatus::kError;
  r.error = std::string(what) + ": " + std::strerror(err);
  return r;
}

IoResult hangup(const char* what) {
  IoResult r;
  r.status = IoStatus::kDisconnected;
  r.error = std::string(what) + ": device hung up";
  return r;
}

}  // namespace

const char* ioStatusName(IoStatus status) {
  switch (status) {
    case IoStatus::kOk:
      return "ok";
    case IoStatus::kTimeout:
      return "timeout";
    case IoStatus::kNotOpen:
      return "not open";
    case IoStatus::kDisconnected:
      return "disconnected";
    case IoStatus::kError:
      return "error";
  }
  return "?";
}

bool isDisconnectErrno(int err) {
  return err == EIO || err == ENXIO || err == ENODEV || err == EBADF || err == EPIPE;
}

IoResult fdRead(int fd, std::uint8_t* data, std::size_t capacity,
                std::chrono::milliseconds timeout) {
  if (fd < 0) return IoResult{IoStatus::kNotOpen, 0, "port not open"};
  const auto deadline = Clock::now() + timeout;
  while (true) {
    pollfd p{fd, POLLIN, 0};
    const int n = ::poll(&p, 1, remainingMs(deadline));
    if (n < 0) {
      if (errno == EINTR) continue;
      return failure(errno, "poll");
    }
    if (n == 0) return IoResult{IoStatus::kTimeout, 0, {}};
    // Data first: a device that sent its last bytes and then hung up still delivers them.
    if (p.revents & POLLIN) {
      const ssize_t got = ::read(fd, data, capacity);
      if (got > 0) return IoResult{IoStatus::kOk, static_cast<std::size_t>(got), {}};
      if (got == 0) return hangup("read");  // EOF on a tty: the other end is gone
      if (errno == EAGAIN || errno == EINTR) continue;
      return failure(errno, "read");
    }
    if (p.revents & (POLLHUP | POLLERR | POLLNVAL)) return hangup("poll");
  }
}

IoResult fdWrite(int fd, const std::uint8_t* data, std::size_t size,
                 std::chrono::milliseconds timeout) {
  if (fd < 0) return IoResult{IoStatus::kNotOpen, 0, "port not open"};
  const auto deadline = Clock::now() + timeout;
  std::size_t done = 0;
  while (done < size) {
    const ssize_t put = ::write(fd, data + done, size - done);
    if (put > 0) {
      done += static_cast<std::size_t>(put);
      continue;
    }
    if (put < 0 && errno != EAGAIN && errno != EINTR) {
      IoResult r = failure(errno, "write");
      r.bytes = done;
      return r;
    }
    // The output queue is full (a board that stopped reading): wait for room.
    pollfd p{fd, POLLOUT, 0};
    const int n = ::poll(&p, 1, remainingMs(deadline));
    if (n < 0 && errno != EINTR) {
      IoResult r = failure(errno, "poll");
      r.bytes = done;
      return r;
    }
    if (n == 0) return IoResult{IoStatus::kTimeout, done, "write timed out"};
    if (n > 0 && (p.revents & (POLLHUP | POLLERR | POLLNVAL))) {
      IoResult r = hangup("write");
      r.bytes = done;
      return r;
    }
  }
  return IoResult{IoStatus::kOk, done, {}};
}

}  // namespace sign_hand::actuate
