#include "sign_hand/actuate/motor_link.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <utility>

namespace sign_hand::actuate {
namespace {

using SteadyClock = std::chrono::steady_clock;

SteadyClock::duration seconds(double s) {
  return std::chrono::duration_cast<SteadyClock::duration>(
      std::chrono::duration<double>(std::max(0.0, s)));
}

std::chrono::milliseconds millis(SteadyClock::duration d) {
  return std::max(std::chrono::milliseconds(0),
                  std::chrono::duration_cast<std::chrono::milliseconds>(d));
}

double systemNow() {
  return std::chrono::duration<double>(std::chrono::system_clock::now().time_since_epoch()).count();
}

std::string formatSeconds(double s) {
  char buf[32];
  std::snprintf(buf, sizeof(buf), "%.1f", s);
  return buf;
}

// Idle granularity: how quickly an idle link notices a hang-up between heartbeats.
constexpr auto kIdlePoll = std::chrono::milliseconds(50);
// While the board stays silent its warning repeats at most this often (bounded log rate).
constexpr auto kSilenceWarningPeriod = std::chrono::seconds(2);

}  // namespace

std::string formatStats(const MotorLinkStats& s) {
  return "submitted " + std::to_string(s.submitted) + ", superseded " +
         std::to_string(s.superseded) + ", held (disabled) " +
         std::to_string(s.held_while_disabled) + ", frames " + std::to_string(s.frames_written) +
         ", acks " + std::to_string(s.acks) + ", nacks " + std::to_string(s.nacks) +
         ", ack timeouts " + std::to_string(s.ack_timeouts) + ", retransmissions " +
         std::to_string(s.retransmissions) + ", failed " + std::to_string(s.failed) +
         ", write errors " + std::to_string(s.write_errors) + ", disconnects " +
         std::to_string(s.disconnects) + ", reconnects " + std::to_string(s.reconnects) +
         ", open failures " + std::to_string(s.open_failures) + ", rx bad crc " +
         std::to_string(s.rx.bad_crc) + ", rx garbage bytes " + std::to_string(s.rx.garbage_bytes) +
         ", board silences " + std::to_string(s.board_silences) +
         (s.board_silent ? ", board SILENT for " + std::to_string(s.silent_for) + " s" : "");
}

MotorLink::MotorLink(std::unique_ptr<SerialPort> port, MotorLinkConfig config,
                     WrittenCallback on_written, LogFn log, NowFn now)
    : config_(std::move(config)),
      port_(std::move(port)),
      port_name_(port_->name()),
      on_written_(std::move(on_written)),
      log_(std::move(log)),
      now_(now ? std::move(now) : NowFn(systemNow)),
      desired_enabled_(config_.enabled_on_start) {}

MotorLink::~MotorLink() { stop(); }

void MotorLink::start() {
  if (thread_.joinable()) return;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    stop_ = false;
  }
  thread_ = std::thread(&MotorLink::run, this);
}

void MotorLink::stop() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    stop_ = true;
  }
  wake_.notify_all();
  if (thread_.joinable()) thread_.join();
  if (port_->isOpen()) port_->close();
  connected_ = false;
}

void MotorLink::submit(TargetCommand command) {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    ++stats_.submitted;
    if (!desired_enabled_)
      ++stats_.held_while_disabled;
    else if (target_dirty_)
      ++stats_.superseded;
    current_ = std::move(command);
    have_target_ = true;
    target_dirty_ = true;
  }
  wake_.notify_all();
}

void MotorLink::setEnabled(bool enabled) {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    desired_enabled_ = enabled;
  }
  wake_.notify_all();
}

bool MotorLink::boardEnabled() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return board_enabled_;
}

bool MotorLink::enabled() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return desired_enabled_;
}

MotorLinkStats MotorLink::stats() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return stats_;
}

void MotorLink::log(LogLevel level, const std::string& key, const std::string& message) {
  throttle_.log(log_, level, key, port_name_ + ": " + message);
}

bool MotorLink::sleepUnlessStopped(SteadyClock::duration duration) {
  std::unique_lock<std::mutex> lock(mutex_);
  return !wake_.wait_for(lock, duration, [this] { return stop_; });
}

bool MotorLink::waitForWork(SteadyClock::duration timeout) {
  std::unique_lock<std::mutex> lock(mutex_);
  // Mirrors the choice in run(): an unsynchronised enable state is not work while the link
  // is suspect (the heartbeat probes first), or this would spin.
  return wake_.wait_for(lock, timeout, [this] {
    return stop_ || (!suspect_ && (needs_sync_ || desired_enabled_ != board_enabled_)) ||
           (target_dirty_ && board_enabled_ && desired_enabled_);
  });
}

bool MotorLink::ensureOpen(double& backoff) {
  if (port_->isOpen()) return true;
  std::string error;
  if (!port_->open(error)) {
    {
      std::lock_guard<std::mutex> lock(mutex_);
      ++stats_.open_failures;
    }
    log(LogLevel::kError, "open",
        error + "; retrying (every " + formatSeconds(backoff) + " s, backing off to " +
            formatSeconds(config_.reconnect_period_max) + " s)");
    sleepUnlessStopped(seconds(backoff));
    backoff =
        std::min(backoff * 2.0, std::max(config_.reconnect_period, config_.reconnect_period_max));
    return false;
  }
  throttle_.reset("open");
  backoff = config_.reconnect_period;
  decoder_.reset();
  bool reconnect;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    reconnect = ever_connected_;
    if (reconnect) ++stats_.reconnects;
    ever_connected_ = true;
    // A fresh connection may be a freshly powered board: tell it everything again.
    needs_sync_ = true;
    suspect_ = false;
    if (have_target_) target_dirty_ = true;
    stats_.board_silent = false;  // a new connection: judged afresh
    stats_.silent_for = 0.0;
  }
  have_unanswered_ = false;
  connected_ = true;
  if (log_) log_(LogLevel::kInfo, port_name_ + (reconnect ? ": reconnected" : ": connected"));
  return true;
}

void MotorLink::noteSilence() {
  const auto now = SteadyClock::now();
  if (!have_unanswered_ || now - unanswered_since_ < seconds(config_.ack_timeout) * 0.999) return;
  const double silent_for = std::chrono::duration<double>(now - unanswered_since_).count();
  bool first;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    first = !stats_.board_silent;
    if (first) ++stats_.board_silences;
    stats_.board_silent = true;
    stats_.silent_for = silent_for;
  }
  // The first at once, then at most one line per kSilenceWarningPeriod while it stays silent.
  if (first || now - last_silence_warning_ >= kSilenceWarningPeriod) {
    last_silence_warning_ = now;
    if (log_) {
      char buf[64];
      std::snprintf(buf, sizeof(buf), "%.2f", silent_for);
      log_(LogLevel::kWarn, port_name_ + ": board not acknowledging: no answer for " + buf +
                                " s (" + (first ? "just now" : "still") + "; silences so far " +
                                std::to_string(stats().board_silences) + ")");
    }
  }
}

void MotorLink::noteAnswer() {
  const auto now = SteadyClock::now();
  const double silent_for =
      have_unanswered_ ? std::chrono::duration<double>(now - unanswered_since_).count() : 0.0;
  have_unanswered_ = false;
  bool was_silent;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    was_silent = stats_.board_silent;
    stats_.board_silent = false;
    stats_.silent_for = 0.0;
  }
  if (was_silent && log_) {
    char buf[64];
    std::snprintf(buf, sizeof(buf), "%.2f", silent_for);
    log_(LogLevel::kInfo, port_name_ + ": board answers again after " + buf + " s of silence");
  }
}

void MotorLink::lostPort(const std::string& why) {
  port_->close();
  connected_ = false;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    ++stats_.disconnects;
  }
  log(LogLevel::kError, "lost", "device lost (" + why + "); reconnecting");
}

MotorLink::TxResult MotorLink::transact(const Frame& frame, int& attempts, double& write_time,
                                        Reply& reply) {
  const std::vector<std::uint8_t> bytes = encodeFrame(frame);
  const bool is_set = frame.type != static_cast<std::uint8_t>(MessageType::kEnable) &&
                      frame.type != static_cast<std::uint8_t>(MessageType::kPing);
  attempts = 0;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    ++stats_.transactions;
  }
  for (int attempt = 0; attempt <= std::max(0, config_.retries); ++attempt) {
    {
      std::lock_guard<std::mutex> lock(mutex_);
      if (stop_) return TxResult::kStopped;
      // A newer target arrived while this one went unanswered: retransmitting the old one
      // would only delay the one that matters.
      if (attempt > 0 && is_set && target_dirty_) return TxResult::kSuperseded;
      if (attempt > 0) ++stats_.retransmissions;
    }
    ++attempts;
    const IoResult w =
        port_->write(bytes.data(), bytes.size(), millis(seconds(config_.write_timeout)));
    if (w.status != IoStatus::kOk) {
      {
        std::lock_guard<std::mutex> lock(mutex_);
        ++stats_.write_errors;
      }
      if (w.status == IoStatus::kDisconnected || w.status == IoStatus::kError ||
          w.status == IoStatus::kNotOpen) {
        lostPort(w.error);
        return TxResult::kDisconnected;
      }
      log(LogLevel::kWarn, "write", "write timed out (is the board reading?)");
      continue;
    }
    write_time = now_();
    {
      std::lock_guard<std::mutex> lock(mutex_);
      ++stats_.frames_written;
    }
    if (!have_unanswered_) {
      have_unanswered_ = true;
      unanswered_since_ = SteadyClock::now();
    }
    const auto deadline = SteadyClock::now() + seconds(config_.ack_timeout);
    bool retransmit_now = false;
    while (!retransmit_now) {
      const auto left = deadline - SteadyClock::now();
      if (left <= SteadyClock::duration::zero()) break;
      std::uint8_t buf[128];
      const IoResult r = port_->read(buf, sizeof(buf), millis(left) + std::chrono::milliseconds(1));
      if (r.status == IoStatus::kTimeout) break;
      if (r.status != IoStatus::kOk) {
        lostPort(r.error);
        return TxResult::kDisconnected;
      }
      const std::vector<DecodeEvent> events = decoder_.feed(buf, r.bytes);
      {
        std::lock_guard<std::mutex> lock(mutex_);
        stats_.rx = decoder_.stats();
      }
      for (const DecodeEvent& e : events) {
        Reply candidate;
        if (e.kind != DecodeEvent::Kind::kFrame || !parseReply(e.frame, candidate)) continue;
        noteAnswer();  // any well-formed reply: the board is alive
        if (candidate.seq != frame.seq) {
          std::lock_guard<std::mutex> lock(mutex_);
          ++stats_.stale_replies;  // a late answer to an earlier attempt or frame
          continue;
        }
        std::lock_guard<std::mutex> lock(mutex_);
        if (candidate.ack) {
          ++stats_.acks;
          reply = candidate;
          return TxResult::kAcked;
        }
        ++stats_.nacks;
        // The board saw a damaged copy: send it again. Any other refusal will not change.
        if (candidate.status == static_cast<std::uint8_t>(NackError::kBadCrc)) {
          retransmit_now = true;
          break;
        }
        reply = candidate;
        return TxResult::kNacked;
      }
    }
    if (!retransmit_now) {
      {
        std::lock_guard<std::mutex> lock(mutex_);
        ++stats_.ack_timeouts;
      }
      // Checked on every unanswered attempt, so a board that stops answering is reported
      // within one ack_timeout even while new targets keep superseding the retransmissions.
      noteSilence();
    }
  }
  std::lock_guard<std::mutex> lock(mutex_);
  ++stats_.failed;
  return TxResult::kTimedOut;
}

void MotorLink::sendEnable(bool enabled) {
  int attempts = 0;
  double write_time = 0.0;
  Reply reply;
  const Frame frame = makeEnable(next_seq_++, enabled);
  const TxResult result = transact(frame, attempts, write_time, reply);
  {
    std::lock_guard<std::mutex> lock(mutex_);
    if (result == TxResult::kAcked) {
      board_enabled_ = enabled;
      needs_sync_ = false;
      suspect_ = false;
      // After torque comes on the board should show the current posture, even an old one.
      if (enabled && have_target_) target_dirty_ = true;
    } else if (result == TxResult::kTimedOut || result == TxResult::kNacked) {
      // Do not hammer a silent or refusing board: the heartbeat probes it first.
      suspect_ = true;
    }
  }
  if (result == TxResult::kAcked && log_)
    log_(LogLevel::kInfo, port_name_ + (enabled ? ": motors enabled" : ": motors disabled"));
  else if (result == TxResult::kTimedOut)
    log(LogLevel::kWarn, "enable", "no answer to the enable frame; probing the board");
  else if (result == TxResult::kNacked)
    log(LogLevel::kError, "enable-nack",
        std::string("board refused the enable frame: ") + nackErrorName(reply.status));
}

void MotorLink::sendTarget(const TargetCommand& command) {
  int attempts = 0;
  Reply reply;
  WrittenFrame report;
  const Frame frame = makeSetTargets(next_seq_++, config_.group, command.targets);
  const TxResult result = transact(frame, attempts, report.write_time, reply);
  if (result == TxResult::kStopped || attempts == 0) return;
  report.seq = frame.seq;
  for (double t : command.targets) report.targets.push_back(fromWire(toWire(t)));
  report.source = command.source;
  report.acknowledged = result == TxResult::kAcked;
  report.attempts = attempts;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    report.enabled = board_enabled_;
    switch (result) {
      case TxResult::kAcked:
        suspect_ = false;
        break;
      case TxResult::kTimedOut:
        suspect_ = true;
        break;
      case TxResult::kSuperseded:
        ++stats_.superseded;  // abandoned mid-retransmission for a newer target
        break;
      case TxResult::kNacked:
        if (reply.status == static_cast<std::uint8_t>(NackError::kDisabled)) {
          // The board lost its torque state (it reset without a USB re-enumeration).
          needs_sync_ = true;
          target_dirty_ = true;
        }
        break;
      default:
        break;
    }
  }
  if (result == TxResult::kTimedOut)
    log(LogLevel::kWarn, "timeout",
        "no ACK for seq " + std::to_string(frame.seq) + " after " + std::to_string(attempts) +
            " attempts");
  else if (result == TxResult::kNacked)
    log(LogLevel::kError, std::string("nack-") + nackErrorName(reply.status),
        "board refused seq " + std::to_string(frame.seq) + ": " + nackErrorName(reply.status));
  if (on_written_) on_written_(report);
}

void MotorLink::sendPing() {
  int attempts = 0;
  double write_time = 0.0;
  Reply reply;
  const TxResult result = transact(makePing(next_seq_++), attempts, write_time, reply);
  std::lock_guard<std::mutex> lock(mutex_);
  if (result == TxResult::kAcked) {
    // The board answers again after a silence: it may have reset, so resynchronise.
    if (suspect_) {
      needs_sync_ = true;
      if (have_target_) target_dirty_ = true;
    }
    suspect_ = false;
    // The ACK flags tell the board's torque state; a mismatch means it reset behind our back.
    if (((reply.status & kFlagEnabled) != 0) != board_enabled_) needs_sync_ = true;
  } else if (result == TxResult::kTimedOut) {
    suspect_ = true;
  }
}

void MotorLink::drainIdle() {
  // Reading while idle both discards unsolicited bytes and notices a hang-up promptly.
  std::uint8_t buf[128];
  const IoResult r = port_->read(buf, sizeof(buf), std::chrono::milliseconds(0));
  if (r.status == IoStatus::kOk) {
    decoder_.feed(buf, r.bytes);
    std::lock_guard<std::mutex> lock(mutex_);
    stats_.rx = decoder_.stats();
  } else if (r.status != IoStatus::kTimeout) {
    lostPort(r.error);
  }
}

void MotorLink::run() {
  double backoff = config_.reconnect_period;
  auto last_activity = SteadyClock::now();
  while (true) {
    {
      std::lock_guard<std::mutex> lock(mutex_);
      if (stop_) break;
    }
    if (!ensureOpen(backoff)) continue;

    enum class Next { kEnable, kTarget, kIdle } next = Next::kIdle;
    bool enable_value = false;
    TargetCommand target;
    {
      std::lock_guard<std::mutex> lock(mutex_);
      if (!suspect_ && (needs_sync_ || desired_enabled_ != board_enabled_)) {
        next = Next::kEnable;
        enable_value = desired_enabled_;
      } else if (target_dirty_ && board_enabled_ && desired_enabled_) {
        next = Next::kTarget;
        target = current_;
        target_dirty_ = false;
      }
    }
    if (next == Next::kEnable) {
      sendEnable(enable_value);
      last_activity = SteadyClock::now();
      continue;
    }
    if (next == Next::kTarget) {
      sendTarget(target);
      last_activity = SteadyClock::now();
      continue;
    }
    // Idle (or suspect): ping when the heartbeat is due, otherwise wait for work.
    // A suspect link is probed even with heartbeats off, or it could never resynchronise.
    bool suspect;
    {
      std::lock_guard<std::mutex> lock(mutex_);
      suspect = suspect_;
    }
    const double probe_period = config_.heartbeat_period > 0.0
                                    ? config_.heartbeat_period
                                    : (suspect ? config_.reconnect_period : 0.0);
    if (probe_period > 0.0 && SteadyClock::now() - last_activity >= seconds(probe_period)) {
      sendPing();
      last_activity = SteadyClock::now();
      continue;
    }
    waitForWork(kIdlePoll);
    if (port_->isOpen()) drainIdle();
  }
  if (port_->isOpen()) port_->close();
  connected_ = false;
}

}  // namespace sign_hand::actuate
