#include "sign_hand/actuate/trajectory_player.h"

#include <algorithm>
#include <cmath>
#include <utility>

namespace sign_hand::actuate {
namespace {

// Index arithmetic tolerates the rounding of k / rate: 2.0 s at 50 Hz is 100 periods, not 100.000
// 000 1 (which ceil would make 101).
constexpr double kIndexEpsilon = 1e-9;

}  // namespace

TrajectoryPlayer::TrajectoryPlayer(double rate, SubmitFn submit)
    : rate_(rate > 0.0 && std::isfinite(rate) ? rate : 50.0), submit_(std::move(submit)) {}

void TrajectoryPlayer::start(const Trajectory& trajectory, CommandSource source, double now) {
  interrupt();
  trajectory_ = trajectory;
  source_ = std::move(source);
  start_time_ = now;
  playing_rate_ = rate_;
  last_index_ = static_cast<long>(std::ceil(trajectory_.duration() * rate_ - kIndexEpsilon));
  last_index_ = std::max(0L, last_index_);
  next_index_ = 0;
  playing_ = true;
  ++stats_.started;
  tick(now);
}

bool TrajectoryPlayer::tick(double now) {
  if (!playing_) return false;
  const double elapsed = std::max(0.0, now - start_time_);
  const long due =
      std::min(last_index_, static_cast<long>(std::floor(elapsed * playing_rate_ + kIndexEpsilon)));
  if (due >= next_index_) {
    stats_.skipped += static_cast<std::size_t>(due - next_index_);
    submitSample(due);
    next_index_ = due + 1;
  }
  if (next_index_ > last_index_) {
    playing_ = false;
    ++stats_.completed;
  }
  return playing_;
}

bool TrajectoryPlayer::setRate(double rate) {
  if (!(rate > 0.0 && std::isfinite(rate))) return false;
  rate_ = rate;
  return true;
}

bool TrajectoryPlayer::interrupt() {
  if (!playing_) return false;
  playing_ = false;
  ++stats_.interrupted;
  return true;
}

void TrajectoryPlayer::submitSample(long index) {
  const double t = std::min(static_cast<double>(index) / playing_rate_, trajectory_.duration());
  TargetCommand command;
  command.targets = trajectory_.sample(t);
  command.source = source_;
  ++stats_.samples;
  if (submit_) submit_(std::move(command));
}

}  // namespace sign_hand::actuate
