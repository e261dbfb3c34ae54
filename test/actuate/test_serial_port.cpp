// TermiosSerialPort against a pty pair: raw transfer both ways, timeouts, configuration errors
// and the device vanishing.
#include <fcntl.h>
#include <gtest/gtest.h>
#include <sys/ioctl.h>
#include <unistd.h>

#include <chrono>

#include "sign_hand/actuate/pty_port.h"
#include "sign_hand/actuate/termios_serial_port.h"

using namespace sign_hand::actuate;
using namespace std::chrono_literals;

namespace {

using Bytes = std::vector<std::uint8_t>;

// Reads until `count` bytes arrived or the (generous) deadline passed.
Bytes readAtLeast(SerialPort& port, std::size_t count) {
  Bytes out;
  const auto deadline = std::chrono::steady_clock::now() + 5s;
  std::uint8_t buf[256];
  while (out.size() < count && std::chrono::steady_clock::now() < deadline) {
    const IoResult r = port.read(buf, sizeof(buf), 100ms);
    if (r.status == IoStatus::kOk)
      out.insert(out.end(), buf, buf + r.bytes);
    else if (r.status != IoStatus::kTimeout)
      break;
  }
  return out;
}

class PtyFixture : public ::testing::Test {
 protected:
  void SetUp() override {
    std::string error;
    ASSERT_TRUE(board_.open(error)) << error;
  }
  PtyPort board_;
};

}  // namespace

TEST_F(PtyFixture, RawBytesPassUnchangedBothWays) {
  TermiosSerialPort pc(board_.slavePath(), 115200);
  std::string error;
  ASSERT_TRUE(pc.open(error)) << error;
  EXPECT_TRUE(pc.isOpen());
  // Every byte value, including the ones a cooked tty would eat or translate (^C, ^D, CR, LF,
  // XON/XOFF, DEL).
  Bytes all(256);
  for (int i = 0; i < 256; ++i) all[i] = static_cast<std::uint8_t>(i);
  ASSERT_EQ(pc.write(all.data(), all.size(), 1s).status, IoStatus::kOk);
  EXPECT_EQ(readAtLeast(board_, all.size()), all);
  ASSERT_EQ(board_.write(all.data(), all.size(), 1s).status, IoStatus::kOk);
  EXPECT_EQ(readAtLeast(pc, all.size()), all);
}

TEST_F(PtyFixture, ReadTimesOutQuietly) {
  TermiosSerialPort pc(board_.slavePath(), 115200);
  std::string error;
  ASSERT_TRUE(pc.open(error)) << error;
  std::uint8_t buf[8];
  const IoResult r = pc.read(buf, sizeof(buf), 20ms);
  EXPECT_EQ(r.status, IoStatus::kTimeout);
  EXPECT_EQ(r.bytes, 0u);
}

TEST_F(PtyFixture, BoardHangUpIsReportedAsDisconnect) {
  TermiosSerialPort pc(board_.slavePath(), 115200);
  std::string error;
  ASSERT_TRUE(pc.open(error)) << error;
  board_.close();
  std::uint8_t buf[8];
  IoResult r = pc.read(buf, sizeof(buf), 1s);
  EXPECT_EQ(r.status, IoStatus::kDisconnected) << ioStatusName(r.status) << " " << r.error;
  const std::uint8_t byte = 0x55;
  r = pc.write(&byte, 1, 1s);
  EXPECT_EQ(r.status, IoStatus::kDisconnected) << ioStatusName(r.status) << " " << r.error;
}

TEST_F(PtyFixture, PortIsOpenedForExclusiveAccess) {
  TermiosSerialPort first(board_.slavePath(), 115200);
  std::string error;
  ASSERT_TRUE(first.open(error)) << error;
  if (::geteuid() == 0) {
    // Root may open an exclusive tty anyway; read the flag instead (TIOCGEXCL, Linux 3.8+).
    const int fd = ::open(board_.slavePath().c_str(), O_RDWR | O_NOCTTY | O_NONBLOCK);
    ASSERT_GE(fd, 0);
    int exclusive = 0;
    ASSERT_EQ(::ioctl(fd, TIOCGEXCL, &exclusive), 0);
    EXPECT_NE(exclusive, 0);
    ::close(fd);
  } else {
    TermiosSerialPort second(board_.slavePath(), 115200);
    EXPECT_FALSE(second.open(error));
    EXPECT_NE(error.find("busy"), std::string::npos) << error;
  }
  first.close();  // releases the flag for the next client
  const int fd = ::open(board_.slavePath().c_str(), O_RDWR | O_NOCTTY | O_NONBLOCK);
  ASSERT_GE(fd, 0);
  int exclusive = 1;
  ASSERT_EQ(::ioctl(fd, TIOCGEXCL, &exclusive), 0);
  EXPECT_EQ(exclusive, 0);
  ::close(fd);
}

TEST(TermiosSerialPort, MissingDeviceFailsWithTheReason) {
  TermiosSerialPort port("/nonexistent/ttyACM9", 115200);
  std::string error;
  EXPECT_FALSE(port.open(error));
  EXPECT_FALSE(port.isOpen());
  EXPECT_NE(error.find("/nonexistent/ttyACM9"), std::string::npos) << error;
  EXPECT_NE(error.find("No such file"), std::string::npos) << error;
  std::uint8_t buf[1];
  EXPECT_EQ(port.read(buf, 1, 1ms).status, IoStatus::kNotOpen);
  EXPECT_EQ(port.write(buf, 1, 1ms).status, IoStatus::kNotOpen);
}

TEST(TermiosSerialPort, NonTerminalIsRefused) {
  TermiosSerialPort port("/dev/null", 115200);
  std::string error;
  EXPECT_FALSE(port.open(error));
  EXPECT_NE(error.find("not a terminal"), std::string::npos) << error;
}

TEST(TermiosSerialPort, UnsupportedBaudIsAClearError) {
  EXPECT_TRUE(TermiosSerialPort::isSupportedBaud(115200));
  EXPECT_TRUE(TermiosSerialPort::isSupportedBaud(9600));
  EXPECT_FALSE(TermiosSerialPort::isSupportedBaud(115201));
  EXPECT_FALSE(TermiosSerialPort::isSupportedBaud(0));
  PtyPort board;
  std::string error;
  ASSERT_TRUE(board.open(error)) << error;
  TermiosSerialPort port(board.slavePath(), 12345);
  EXPECT_FALSE(port.open(error));
  EXPECT_NE(error.find("unsupported baud rate 12345"), std::string::npos) << error;
}

TEST(TermiosSerialPort, ReopensThroughASymlinkToANewDevice) {
  const std::string link = ::testing::TempDir() + "sign_hand_test_port_link";
  PtyPort first;
  std::string error;
  ASSERT_TRUE(first.open(error)) << error;
  ::unlink(link.c_str());
  ASSERT_EQ(::symlink(first.slavePath().c_str(), link.c_str()), 0);
  TermiosSerialPort pc(link, 115200);
  ASSERT_TRUE(pc.open(error)) << error;
  first.close();  // the device goes away ...
  std::uint8_t buf[4];
  EXPECT_EQ(pc.read(buf, sizeof(buf), 1s).status, IoStatus::kDisconnected);
  PtyPort second;  // ... and comes back as another /dev/pts/N
  ASSERT_TRUE(second.open(error)) << error;
  ::unlink(link.c_str());
  ASSERT_EQ(::symlink(second.slavePath().c_str(), link.c_str()), 0);
  ASSERT_TRUE(pc.open(error)) << error;
  const std::uint8_t byte = 0xA5;
  ASSERT_EQ(pc.write(&byte, 1, 1s).status, IoStatus::kOk);
  EXPECT_EQ(readAtLeast(second, 1), Bytes{0xA5});
  ::unlink(link.c_str());
}
