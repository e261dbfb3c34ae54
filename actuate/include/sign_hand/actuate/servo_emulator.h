// The servo board on a pseudo-terminal: a ServoBoard answering on a pty whose slave is
// symlinked to a fixed path (e.g. /tmp/sign_hand_servo_hand), so a motor node configured with
// ~port:=<that path> talks to it exactly as to the real board. Runs its own thread.
//
// Fault injection for the reconnect path: after `fail_after` accepted frames it closes the pty
// (clients see a hang-up, as when the USB cable is pulled), removes the link, and after
// `recreate_after` seconds creates a new pty (a new /dev/pts/N) and points the link at it; the
// board restarts from power-on state, as real hardware would.
#pragma once

#include <atomic>
#include <chrono>
#include <functional>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "sign_hand/actuate/link_log.h"
#include "sign_hand/actuate/pty_port.h"
#include "sign_hand/actuate/servo_board.h"

namespace sign_hand::actuate {

struct ServoEmulatorConfig {
  std::string link;  // symlink to create for the pty slave; empty: no link (use slavePath())
  JointGroup group = JointGroup::kHand;
  int fail_after = 0;           // hang up after this many accepted frames; 0: never
  double recreate_after = 1.0;  // s between a hang-up and the new pty
};

class ServoEmulator {
 public:
  // Called on the emulator's thread for every accepted frame.
  using CommandCallback = std::function<void(const BoardCommand&)>;

  ServoEmulator(ServoEmulatorConfig config, CommandCallback on_command, LogFn log);
  ~ServoEmulator();
  ServoEmulator(const ServoEmulator&) = delete;
  ServoEmulator& operator=(const ServoEmulator&) = delete;

  // Creates the pty and link and starts the thread; false with a reason on failure.
  bool start(std::string& error);
  void stop();  // joins the thread, closes the pty, removes the link

  // Simulates an unplug now: the pty closes and returns after `recreate_after` seconds.
  void hangUp(double recreate_after);
  void dropNextFrames(int count);
  void nackNextFrames(int count, NackError error);

  std::string slavePath() const;
  std::vector<double> targets() const;
  bool enabled() const;
  ServoBoardStats stats() const;
  int generation() const { return generation_; }  // ptys created so far

 private:
  bool openPty(std::string& error);  // caller holds mutex_
  void closePty();                   // caller holds mutex_
  void run();

  ServoEmulatorConfig config_;
  CommandCallback on_command_;
  LogFn log_;
  mutable std::mutex mutex_;  // guards board_, port_, reopen_at_, frames_since_open_
  ServoBoard board_;
  PtyPort port_;
  int frames_since_open_ = 0;
  std::chrono::steady_clock::time_point reopen_at_{};
  std::atomic<int> generation_{0};
  std::atomic<bool> running_{false};
  std::thread thread_;
};

}  // namespace sign_hand::actuate
