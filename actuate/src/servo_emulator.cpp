#include "sign_hand/actuate/servo_emulator.h"

#include "sign_hand/actuate/pty_link.h"

#include <utility>

namespace sign_hand::actuate {

ServoEmulator::ServoEmulator(ServoEmulatorConfig config, CommandCallback on_command, LogFn log)
    : config_(std::move(config)),
      on_command_(std::move(on_command)),
      log_(std::move(log)),
      board_(config_.group) {}

ServoEmulator::~ServoEmulator() { stop(); }

bool ServoEmulator::openPty(std::string& error) {
  if (!port_.open(error)) return false;
  if (!config_.link.empty() && !replaceSymlink(port_.slavePath(), config_.link, error)) {
    port_.close();
    return false;
  }
  board_.reset();
  frames_since_open_ = 0;
  ++generation_;
  if (log_)
    log_(LogLevel::kInfo,
         "pty " + port_.slavePath() + (config_.link.empty() ? "" : " linked at " + config_.link));
  return true;
}

void ServoEmulator::closePty() {
  if (!port_.isOpen()) return;
  if (!config_.link.empty()) removeSymlinkTo(config_.link, port_.slavePath());
  port_.close();
}

bool ServoEmulator::start(std::string& error) {
  if (running_) return true;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    if (!openPty(error)) return false;
  }
  running_ = true;
  thread_ = std::thread(&ServoEmulator::run, this);
  return true;
}

void ServoEmulator::stop() {
  if (running_.exchange(false) && thread_.joinable()) thread_.join();
  std::lock_guard<std::mutex> lock(mutex_);
  closePty();
}

void ServoEmulator::hangUp(double recreate_after) {
  std::lock_guard<std::mutex> lock(mutex_);
  if (log_) log_(LogLevel::kWarn, "hanging up " + port_.slavePath() + " (fault injection)");
  closePty();
  reopen_at_ = std::chrono::steady_clock::now() +
               std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                   std::chrono::duration<double>(recreate_after));
}

void ServoEmulator::dropNextFrames(int count) {
  std::lock_guard<std::mutex> lock(mutex_);
  board_.dropNextFrames(count);
}

void ServoEmulator::nackNextFrames(int count, NackError error) {
  std::lock_guard<std::mutex> lock(mutex_);
  board_.nackNextFrames(count, error);
}

std::string ServoEmulator::slavePath() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return port_.slavePath();
}

std::vector<double> ServoEmulator::targets() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return board_.targets();
}

bool ServoEmulator::enabled() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return board_.enabled();
}

ServoBoardStats ServoEmulator::stats() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return board_.stats();
}

void ServoEmulator::run() {
  using namespace std::chrono_literals;
  std::uint8_t buf[256];
  while (running_) {
    std::vector<BoardCommand> accepted;
    {
      // The lock is held across a short read so hangUp() cannot close the fd under it; 20 ms
      // keeps the accessors responsive.
      std::unique_lock<std::mutex> lock(mutex_);
      if (!port_.isOpen()) {
        if (std::chrono::steady_clock::now() >= reopen_at_) {
          std::string error;
          if (!openPty(error)) {
            if (log_) log_(LogLevel::kError, error);
            reopen_at_ = std::chrono::steady_clock::now() + 1s;
          }
        }
        lock.unlock();
        std::this_thread::sleep_for(10ms);
        continue;
      }
      const IoResult r = port_.read(buf, sizeof(buf), 20ms);
      if (r.status == IoStatus::kOk) {
        const std::vector<std::uint8_t> reply = board_.receive(buf, r.bytes, &accepted);
        if (!reply.empty()) {
          const IoResult w = port_.write(reply.data(), reply.size(), 100ms);
          if (w.status != IoStatus::kOk && log_)
            log_(LogLevel::kWarn, std::string("reply not sent: ") + ioStatusName(w.status));
        }
        frames_since_open_ += static_cast<int>(accepted.size());
        if (config_.fail_after > 0 && frames_since_open_ >= config_.fail_after) {
          if (log_)
            log_(LogLevel::kWarn,
                 "hanging up after " + std::to_string(frames_since_open_) + " frames (fail_after)");
          closePty();
          reopen_at_ = std::chrono::steady_clock::now() +
                       std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                           std::chrono::duration<double>(config_.recreate_after));
        }
      } else if (r.status != IoStatus::kTimeout) {
        // Not expected while the port holds its own slave fd; back off rather than spin.
        if (log_) log_(LogLevel::kWarn, std::string("pty read: ") + r.error);
        lock.unlock();
        std::this_thread::sleep_for(100ms);
      }
    }
    if (on_command_)
      for (const BoardCommand& c : accepted) on_command_(c);
  }
}

}  // namespace sign_hand::actuate
