// A real serial device (/dev/ttyACM*, /dev/ttyUSB*, or a pty slave): raw 8N1 at a fixed baud,
// exclusive access, flushed on open, poll() timeouts.
#pragma once

#include <string>

#include "sign_hand/actuate/serial_port.h"

namespace sign_hand::actuate {

class TermiosSerialPort : public SerialPort {
 public:
  // `path` may be a symlink (udev's /dev/serial/by-id/..., the emulator's /tmp link); it is
  // resolved at every open, so a device that re-enumerates under a new node is found again.
  TermiosSerialPort(std::string path, int baud_rate);
  ~TermiosSerialPort() override;
  TermiosSerialPort(const TermiosSerialPort&) = delete;
  TermiosSerialPort& operator=(const TermiosSerialPort&) = delete;

  bool open(std::string& error) override;
  void close() override;
  bool isOpen() const override { return fd_ >= 0; }
  IoResult write(const std::uint8_t* data, std::size_t size,
                 std::chrono::milliseconds timeout) override;
  IoResult read(std::uint8_t* data, std::size_t capacity,
                std::chrono::milliseconds timeout) override;
  std::string name() const override { return path_; }

  // true when `baud_rate` is one termios can set (9600 ... 4000000).
  static bool isSupportedBaud(int baud_rate);

 private:
  std::string path_;
  int baud_rate_;
  int fd_ = -1;
};

}  // namespace sign_hand::actuate
