// Plays one Trajectory at a fixed sample rate: sample k is the trajectory at min(k / rate,
// duration), k = 0 .. ceil(duration * rate), so the last sample is exactly the last keyframe and
// a trajectory of D seconds gives ceil(D * rate) + 1 samples. Each sample goes to a submit
// function (the MotorLink's latest-wins mailbox in the node).
//
// ROS-free and clock-free: the caller passes the time to start() and tick(), so tests drive it
// with a fake clock. Not thread-safe: MotorChannel calls it under its mutex, which is also what
// makes an interruption clean (no sample of the old trajectory can be submitted after the
// command that interrupted it).
#pragma once

#include <cstddef>
#include <functional>
#include <string>

#include "sign_hand/actuate/motor_link.h"
#include "sign_hand/actuate/trajectory.h"

namespace sign_hand::actuate {

struct PlayerStats {
  std::size_t started = 0;      // trajectories started
  std::size_t completed = 0;    // played to their last keyframe
  std::size_t interrupted = 0;  // stopped early by a new command or the motors being disabled
  std::size_t samples = 0;      // samples submitted
  std::size_t skipped = 0;      // samples never submitted because a tick came late
};

class TrajectoryPlayer {
 public:
  using SubmitFn = std::function<void(TargetCommand)>;

  // `rate` in Hz (> 0; the node sanitises ~trajectory_rate).
  TrajectoryPlayer(double rate, SubmitFn submit);

  // Starts `trajectory` at time `now` (s) and submits its first sample at once. A running one
  // is interrupted first. Every sample carries `source` (label = the gesture's name).
  void start(const Trajectory& trajectory, CommandSource source, double now);

  // Submits the newest sample due at `now`, if it was not submitted yet; samples a late tick
  // jumped over are counted as skipped, not replayed. Returns whether it is still playing.
  bool tick(double now);

  // Stops a running trajectory; true (and counted) when one was running.
  bool interrupt();

  bool playing() const { return playing_; }
  const std::string& gesture() const { return source_.label; }
  double rate() const { return rate_; }
  // Live tuning: the rate of the next start(); a trajectory playing keeps its own (false and
  // unchanged for a rate that is not finite and > 0).
  bool setRate(double rate);
  const PlayerStats& stats() const { return stats_; }

 private:
  void submitSample(long index);

  double rate_;
  double playing_rate_ = 0.0;  // the rate the running trajectory was started with
  SubmitFn submit_;
  bool playing_ = false;
  Trajectory trajectory_;  // a copy: the table may be reloaded while a gesture plays
  CommandSource source_;
  double start_time_ = 0.0;
  long last_index_ = 0;  // ceil(duration * rate)
  long next_index_ = 0;  // first sample not yet submitted
  PlayerStats stats_;
};

}  // namespace sign_hand::actuate
