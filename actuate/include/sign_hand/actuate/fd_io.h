// poll()-based timed read/write on a non-blocking file descriptor, shared by the termios port
// and the pty port so that both classify errors the same way (what counts as "the device went
// away" is the subtle part: a USB-serial adapter pulled out gives EIO or ENXIO, a closed pty
// master gives POLLHUP and read() == 0).
#pragma once

#include <chrono>
#include <cstddef>
#include <cstdint>

#include "sign_hand/actuate/serial_port.h"

namespace sign_hand::actuate {

IoResult fdRead(int fd, std::uint8_t* data, std::size_t capacity,
                std::chrono::milliseconds timeout);
IoResult fdWrite(int fd, const std::uint8_t* data, std::size_t size,
                 std::chrono::milliseconds timeout);

// errno values that mean the device is gone rather than a transient problem.
bool isDisconnectErrno(int err);

}  // namespace sign_hand::actuate
