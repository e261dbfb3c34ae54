// Connects an AvrBoard's UART to a pseudo-terminal (the motor node opens its slave, linked at a
// fixed path, as it would /dev/ttyACM0) and runs the simulation paced to the wall clock on its
// own thread, 1 ms of simulated time per step. Also the fault switches the tests use: cut the
// line, inject garbage, press reset.
#pragma once

#include <atomic>
#include <cstdint>
#include <functional>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "avr_board.h"
#include "sign_hand/actuate/pty_port.h"

namespace sign_hand::firmware_sim {

class PtyBridge {
 public:
  using Task = std::function<void(AvrBoard&)>;
  using StepFn = std::function<void(AvrBoard&)>;  // after every step, on the bridge thread

  PtyBridge(AvrBoard& board, std::string link);
  ~PtyBridge();
  PtyBridge(const PtyBridge&) = delete;
  PtyBridge& operator=(const PtyBridge&) = delete;

  bool start(std::string& error);  // pty, link, thread
  void stop();

  void onStep(StepFn fn) { on_step_ = std::move(fn); }  // set before start()
  // Runs `task` on the bridge thread before the next step.
  void post(Task task);
  // The line is cut for `seconds`: bytes in both directions are lost.
  void cutLink(double seconds);
  void injectGarbage(std::vector<std::uint8_t> bytes);
  void pressReset() {
    post([](AvrBoard& b) { b.reset(); });
  }

  std::string slavePath() const { return slave_path_; }
  // Simulated time behind the wall clock, s (> 0 when the host cannot keep up).
  double lag() const { return lag_; }
  bool failed() const { return failed_; }
  const std::string& failure() const { return failure_; }

 private:
  void run();

  AvrBoard& board_;
  std::string link_;
  actuate::PtyPort port_;
  std::string slave_path_;
  StepFn on_step_;
  std::mutex mutex_;
  std::vector<Task> tasks_;
  std::uint64_t cut_until_cycle_ = 0;  // bridge thread only
  std::atomic<bool> running_{false};
  std::atomic<bool> failed_{false};
  std::string failure_;
  std::atomic<double> lag_{0.0};
  std::thread thread_;
};

}  // namespace sign_hand::firmware_sim
