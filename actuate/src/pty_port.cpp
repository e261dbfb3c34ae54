#include "sign_hand/actuate/pty_port.h"

#include <fcntl.h>
#include <pty.h>
#include <termios.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

#include "sign_hand/actuate/fd_io.h"

namespace sign_hand::actuate {

PtyPort::~PtyPort() { close(); }

bool PtyPort::open(std::string& error) {
  close();
  // Raw from the start: a cooked slave would echo the board's replies back to the master,
  // and the emulator would read its own ACKs as commands.
  termios tio{};
  ::cfmakeraw(&tio);
  tio.c_cflag |= CLOCAL | CREAD;
  int master = -1;
  int slave = -1;
  char name[256] = {0};
  if (::openpty(&master, &slave, name, &tio, nullptr) != 0) {
    error = std::string("openpty: ") + std::strerror(errno);
    return false;
  }
  const int flags = ::fcntl(master, F_GETFL);
  ::fcntl(master, F_SETFL, flags | O_NONBLOCK);
  ::fcntl(master, F_SETFD, FD_CLOEXEC);
  ::fcntl(slave, F_SETFD, FD_CLOEXEC);
  master_ = master;
  slave_ = slave;
  slave_path_ = name;
  return true;
}

void PtyPort::close() {
  if (slave_ >= 0) ::close(slave_);
  if (master_ >= 0) ::close(master_);
  slave_ = master_ = -1;
  slave_path_.clear();
}

IoResult PtyPort::write(const std::uint8_t* data, std::size_t size,
                        std::chrono::milliseconds timeout) {
  return fdWrite(master_, data, size, timeout);
}

IoResult PtyPort::read(std::uint8_t* data, std::size_t capacity,
                       std::chrono::milliseconds timeout) {
  return fdRead(master_, data, capacity, timeout);
}

}  // namespace sign_hand::actuate
