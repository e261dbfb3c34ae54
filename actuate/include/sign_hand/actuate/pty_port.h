// A pseudo-terminal pair standing in for the servo board's USB-serial device: the emulator
// holds the master (it is the "board"), and the motor node opens the slave path exactly as it
// would open /dev/ttyACM0. PtyPort is the master side as a SerialPort.
#pragma once

#include <string>

#include "sign_hand/actuate/serial_port.h"

namespace sign_hand::actuate {

class PtyPort : public SerialPort {
 public:
  PtyPort() = default;
  ~PtyPort() override;
  PtyPort(const PtyPort&) = delete;
  PtyPort& operator=(const PtyPort&) = delete;

  // Creates a fresh pty pair (openpty from libutil) with the slave in raw mode. The port also
  // keeps the slave open itself: otherwise the master reads EIO/POLLHUP whenever no client has
  // the slave open, and the slave's termios would reset between clients.
  bool open(std::string& error) override;
  // Closes both ends: clients of the slave see a hang-up, as when a USB device is pulled.
  void close() override;
  bool isOpen() const override { return master_ >= 0; }
  IoResult write(const std::uint8_t* data, std::size_t size,
                 std::chrono::milliseconds timeout) override;
  IoResult read(std::uint8_t* data, std::size_t capacity,
                std::chrono::milliseconds timeout) override;
  std::string name() const override { return slave_path_; }

  // The slave device (/dev/pts/N) clients open; empty while closed.
  const std::string& slavePath() const { return slave_path_; }

 private:
  int master_ = -1;
  int slave_ = -1;
  std::string slave_path_;
};

}  // namespace sign_hand::actuate
