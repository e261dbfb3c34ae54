// The byte pipe the motor link talks through, behind an interface so the link can run over a
// real USB-serial device (TermiosSerialPort), a pseudo-terminal (the emulator's side, PtyPort),
// or anything a test supplies. Same split as the velodyne driver's InputSocket / InputPCAP.
#pragma once

#include <chrono>
#include <cstddef>
#include <cstdint>
#include <string>

namespace sign_hand::actuate {

enum class IoStatus {
  kOk,            // bytes > 0 were transferred
  kTimeout,       // nothing within the timeout (not an error)
  kNotOpen,       // called on a closed port
  kDisconnected,  // the device went away (EIO / ENXIO / POLLHUP / EOF): close and reopen
  kError,         // any other failure; `error` says what
};
const char* ioStatusName(IoStatus status);

struct IoResult {
  IoStatus status = IoStatus::kOk;
  std::size_t bytes = 0;
  std::string error;  // human-readable, for kDisconnected / kError
};

class SerialPort {
 public:
  virtual ~SerialPort() = default;

  // Opens the device; false with a reason in `error` (never throws for device problems, since
  // a missing device is an ordinary state for the link: it retries).
  virtual bool open(std::string& error) = 0;
  virtual void close() = 0;
  virtual bool isOpen() const = 0;
  // Writes all of `size` bytes or fails; a partial write before the timeout is kTimeout with
  // `bytes` telling how many went out.
  virtual IoResult write(const std::uint8_t* data, std::size_t size,
                         std::chrono::milliseconds timeout) = 0;
  // Returns as soon as at least one byte is available (up to `capacity`), or on timeout.
  virtual IoResult read(std::uint8_t* data, std::size_t capacity,
                        std::chrono::milliseconds timeout) = 0;
  // The device path or a description, for messages.
  virtual std::string name() const = 0;
};

}  // namespace sign_hand::actuate
