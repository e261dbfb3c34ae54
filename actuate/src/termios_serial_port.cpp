#include "sign_hand/actuate/termios_serial_port.h"

#include <fcntl.h>
#include <sys/ioctl.h>
#include <termios.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <utility>

#include "sign_hand/actuate/fd_io.h"

namespace sign_hand::actuate {
namespace {

struct BaudEntry {
  int baud;
  speed_t speed;
};

// Only the rates termios has constants for; a microcontroller's CDC-ACM port ignores the rate
// entirely, a CH340/FTDI bridge does not, so an unsupported number must fail loudly rather
// than silently fall back.
constexpr BaudEntry kBaudTable[] = {
    {9600, B9600},       {19200, B19200},     {38400, B38400},     {57600, B57600},
    {115200, B115200},   {230400, B230400},   {460800, B460800},   {500000, B500000},
    {576000, B576000},   {921600, B921600},   {1000000, B1000000}, {1152000, B1152000},
    {1500000, B1500000}, {2000000, B2000000}, {2500000, B2500000}, {3000000, B3000000},
    {3500000, B3500000}, {4000000, B4000000},
};

bool lookupBaud(int baud, speed_t& speed) {
  for (const BaudEntry& e : kBaudTable)
    if (e.baud == baud) {
      speed = e.speed;
      return true;
    }
  return false;
}

std::string errnoText(const std::string& what) { return what + ": " + std::strerror(errno); }

}  // namespace

TermiosSerialPort::TermiosSerialPort(std::string path, int baud_rate)
    : path_(std::move(path)), baud_rate_(baud_rate) {}

TermiosSerialPort::~TermiosSerialPort() { close(); }

bool TermiosSerialPort::isSupportedBaud(int baud_rate) {
  speed_t unused;
  return lookupBaud(baud_rate, unused);
}

bool TermiosSerialPort::open(std::string& error) {
  close();
  speed_t speed;
  if (!lookupBaud(baud_rate_, speed)) {
    error = "unsupported baud rate " + std::to_string(baud_rate_) +
            " (supported: 9600, 19200, 38400, 57600, 115200, 230400, 460800, 500000, 576000, "
            "921600, 1000000 ... 4000000)";
    return false;
  }
  // O_NOCTTY: the device must never become our controlling terminal (a hang-up would then
  // SIGHUP the node). O_NONBLOCK: open must not wait for carrier detect; timeouts are poll()'s.
  const int fd = ::open(path_.c_str(), O_RDWR | O_NOCTTY | O_NONBLOCK | O_CLOEXEC);
  if (fd < 0) {
    error = errnoText("cannot open " + path_);
    return false;
  }
  auto fail = [&](const std::string& what) {
    error = errnoText(what + " on " + path_);
    ::close(fd);
    return false;
  };
  if (!::isatty(fd)) {
    ::close(fd);
    error = path_ + " is not a terminal device";
    return false;
  }
  // Exclusive: a second driver (or a stray `cat`) on the same port would steal the ACKs.
  if (::ioctl(fd, TIOCEXCL) != 0) return fail("TIOCEXCL");
  termios tio{};
  if (::tcgetattr(fd, &tio) != 0) return fail("tcgetattr");
  // Raw: no line editing, echo, signals, CR/LF translation or output processing; 8 data bits,
  // no parity, one stop bit; CLOCAL so modem lines do not matter; CREAD to receive at all.
  ::cfmakeraw(&tio);
  tio.c_cflag &= ~static_cast<tcflag_t>(PARENB | CSTOPB | CSIZE | CRTSCTS);
  tio.c_cflag |= CS8 | CLOCAL | CREAD;
  // Reads are non-blocking and timed by poll(), so VMIN/VTIME play no part; zero them so a
  // blocking reader of the same settings would not wait either.
  tio.c_cc[VMIN] = 0;
  tio.c_cc[VTIME] = 0;
  if (::cfsetispeed(&tio, speed) != 0 || ::cfsetospeed(&tio, speed) != 0) return fail("cfsetspeed");
  if (::tcsetattr(fd, TCSANOW, &tio) != 0) return fail("tcsetattr");
  // Bytes queued before we opened belong to nobody we know (a previous session's ACKs, the
  // board's boot banner).
  ::tcflush(fd, TCIOFLUSH);
  fd_ = fd;
  return true;
}

void TermiosSerialPort::close() {
  if (fd_ < 0) return;
  ::ioctl(fd_, TIOCNXCL);
  ::close(fd_);
  fd_ = -1;
}

IoResult TermiosSerialPort::write(const std::uint8_t* data, std::size_t size,
                                  std::chrono::milliseconds timeout) {
  return fdWrite(fd_, data, size, timeout);
}

IoResult TermiosSerialPort::read(std::uint8_t* data, std::size_t capacity,
                                 std::chrono::milliseconds timeout) {
  return fdRead(fd_, data, capacity, timeout);
}

}  // namespace sign_hand::actuate
