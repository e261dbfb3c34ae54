// The PC end of one servo board link (hand or wrist). It owns the serial port on its own
// thread so that ROS callbacks never block on I/O:
//
//   submit()    -> single-slot mailbox: the newest target wins; an unsent older one is counted
//                  as superseded (a classifier at 120 Hz outruns a 115200-baud round trip, and
//                  the hand should show the latest posture, not replay a backlog).
//   setEnabled()-> torque on/off; while off, targets are remembered, not sent, and the current
//                  one goes out right after the board acknowledges the enable.
//   the thread  -> opens the port (retrying with exponential backoff while it is absent),
//                  encodes, writes, waits for the ACK, retransmits on timeout or a bad-CRC NACK,
//                  detects the device vanishing and reopens it (the path may be a symlink that
//                  reappears), re-sends the enable state and the current target after every
//                  (re)connect, and pings the board when idle so a dead link is noticed.
//
// Every set frame written is reported through a callback once its transaction ends (ACKed,
// NACKed or given up), with the time the last write completed.
#pragma once

#include <atomic>
#include <condition_variable>
#include <cstdint>
#include <functional>
#include <memory>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "sign_hand/actuate/frame_decoder.h"
#include "sign_hand/actuate/link_log.h"
#include "sign_hand/actuate/serial_port.h"
#include "sign_hand/actuate/serial_protocol.h"

namespace sign_hand::actuate {

struct MotorLinkConfig {
  JointGroup group = JointGroup::kHand;
  double ack_timeout = 0.1;           // s to wait for the ACK of one attempt
  int retries = 3;                    // retransmissions after the first attempt
  double write_timeout = 0.1;         // s for one frame to leave the port
  double reconnect_period = 0.5;      // s before the first reopen attempt; doubles per failure
  double reconnect_period_max = 5.0;  // s, cap of that backoff
  double heartbeat_period = 1.0;      // s of idle link before a ping; <= 0 disables pings
  bool enabled_on_start = true;       // torque state sent on (re)connect until setEnabled()
};

// Where a target came from, carried through to the report (and MotorCommand).
struct CommandSource {
  std::string label;           // pose label, "" for manual targets
  double stamp = 0.0;          // s, the Prediction's header stamp (0 for none)
  std::int64_t frame_id = -1;  // the Prediction's source_frame_id
};

struct TargetCommand {
  std::vector<double> targets;  // jointCount(group) values, already clamped to [0,1]
  CommandSource source;
};

// One finished set transaction.
struct WrittenFrame {
  std::uint8_t seq = 0;
  std::vector<double> targets;  // as sent (after wire quantisation: what the board will hold)
  CommandSource source;
  double write_time = 0.0;  // s (injected clock), when the last attempt finished writing
  bool acknowledged = false;
  bool enabled = false;  // torque flag at the time of the write
  int attempts = 0;
};

struct MotorLinkStats {
  std::size_t submitted = 0;            // submit() calls
  std::size_t superseded = 0;           // targets replaced before sent or while retransmitted
  std::size_t held_while_disabled = 0;  // targets submitted while torque was off
  std::size_t transactions = 0;         // frames sent to completion (any type)
  std::size_t frames_written = 0;       // including retransmissions
  std::size_t retransmissions = 0;
  std::size_t acks = 0;
  std::size_t nacks = 0;
  std::size_t ack_timeouts = 0;  // attempts without an answer
  std::size_t failed = 0;        // transactions given up after all retries
  std::size_t write_errors = 0;
  std::size_t disconnects = 0;  // port lost while open
  std::size_t reconnects = 0;   // successful opens after the first
  std::size_t open_failures = 0;
  std::size_t stale_replies = 0;   // replies to a seq we were not waiting for
  std::size_t board_silences = 0;  // times the board went silent (no answer for ack_timeout)
  bool board_silent = false;       // it is silent now (reported within one ack_timeout)
  double silent_for = 0.0;         // s since the first unanswered frame, while silent
  DecoderStats rx;                 // the board's bytes as decoded
};

// "written 12 acked 12 nack 0 timeouts 0 ..." for status lines.
std::string formatStats(const MotorLinkStats& stats);

class MotorLink {
 public:
  using WrittenCallback = std::function<void(const WrittenFrame&)>;
  using NowFn = std::function<double()>;  // s; defaults to the system clock

  MotorLink(std::unique_ptr<SerialPort> port, MotorLinkConfig config, WrittenCallback on_written,
            LogFn log, NowFn now = {});
  ~MotorLink();  // stops the thread
  MotorLink(const MotorLink&) = delete;
  MotorLink& operator=(const MotorLink&) = delete;

  void start();
  void stop();

  // Never blocks on I/O; safe from any thread.
  void submit(TargetCommand command);
  void setEnabled(bool enabled);

  bool enabled() const;       // the requested torque state
  bool boardEnabled() const;  // the state the board last acknowledged
  bool connected() const { return connected_; }
  MotorLinkStats stats() const;
  const MotorLinkConfig& config() const { return config_; }
  std::string portName() const { return port_name_; }

 private:
  enum class TxResult { kAcked, kNacked, kTimedOut, kDisconnected, kSuperseded, kStopped };

  void run();
  bool ensureOpen(double& backoff);
  TxResult transact(const Frame& frame, int& attempts, double& write_time, Reply& reply);
  void sendEnable(bool enabled);
  void sendTarget(const TargetCommand& command);
  void sendPing();
  void lostPort(const std::string& why);
  void drainIdle();
  bool waitForWork(std::chrono::steady_clock::duration timeout);  // true: work pending
  bool sleepUnlessStopped(std::chrono::steady_clock::duration duration);
  void log(LogLevel level, const std::string& key, const std::string& message);
  // Board health, thread-only: an attempt went unanswered for ack_timeout / any reply came.
  void noteSilence();
  void noteAnswer();

  const MotorLinkConfig config_;
  std::unique_ptr<SerialPort> port_;  // thread-only after start()
  const std::string port_name_;
  WrittenCallback on_written_;
  LogFn log_;
  NowFn now_;
  LogThrottle throttle_;
  FrameDecoder decoder_;       // thread-only
  std::uint8_t next_seq_ = 0;  // thread-only

  mutable std::mutex mutex_;  // guards everything below
  std::condition_variable wake_;
  bool stop_ = false;
  bool desired_enabled_;
  bool board_enabled_ = false;  // what the board last acknowledged
  bool needs_sync_ = true;      // send the enable state before anything else
  bool suspect_ = false;        // the last transaction went unanswered: probe before resync
  bool have_target_ = false;
  bool target_dirty_ = false;  // current_ not yet sent (or must be re-sent)
  TargetCommand current_;
  bool ever_connected_ = false;
  MotorLinkStats stats_;
  std::chrono::steady_clock::time_point unanswered_since_{};  // first unanswered write
  bool have_unanswered_ = false;
  std::chrono::steady_clock::time_point last_silence_warning_{};

  std::atomic<bool> connected_{false};
  std::thread thread_;
};

}  // namespace sign_hand::actuate
