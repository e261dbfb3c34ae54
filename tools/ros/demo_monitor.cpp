// demo_monitor: watches the running graph and tells the operator what it did.
//
// One line per recognised posture (time, label, confidence, the finger and wrist commands
// the motor nodes wrote to the servo board, and the frame-to-serial latency) and per spotted
// gesture (its span, and the trajectory the motor nodes played: commands written, wrist range),
// and, when the replay ends, a summary against the recording's ground truth: posture accuracy,
// rejections, gesture spotting precision and recall, and the median and p99 latency from frame
// stamp to command written on the serial port.
// Parameters (config/demo_monitor.yaml): ~drain_time, ~summary_file, ~exit_when_done.
#include <algorithm>
#include <cstdio>
#include <fstream>
#include <map>
#include <optional>
#include <vector>

#include <ros/ros.h>
#include <std_msgs/Bool.h>

#include "sign_hand/GroundTruth.h"
#include "sign_hand/MotorCommand.h"
#include "sign_hand/Prediction.h"
#include "sign_hand/eval/gesture_spotting_score.h"
#include "sign_hand/eval/session_score.h"

namespace {

using sign_hand::eval::LatencyStats;

struct PendingLine {
  sign_hand::Prediction prediction;
  ros::WallTime arrived;
  const sign_hand::MotorCommand* hand = nullptr;
  const sign_hand::MotorCommand* wrist = nullptr;
};

class DemoMonitor {
 public:
  DemoMonitor(ros::NodeHandle& nh, ros::NodeHandle& pnh) {
    drain_time_ = pnh.param("drain_time", 1.5);
    line_timeout_ = pnh.param("line_timeout", 0.5);
    gesture_line_delay_ = pnh.param("gesture_line_delay", 6.0);
    summary_file_ = pnh.param<std::string>("summary_file", "");
    exit_when_done_ = pnh.param("exit_when_done", true);
    subs_.push_back(nh.subscribe("ground_truth", 100, &DemoMonitor::onTruth, this));
    subs_.push_back(nh.subscribe("position_hand", 100, &DemoMonitor::onPrediction, this));
    subs_.push_back(nh.subscribe(
        pnh.param<std::string>("hand_commands_topic", "hand_motor_node/commands_written"), 100,
        &DemoMonitor::onHandCommand, this));
    subs_.push_back(nh.subscribe(
        pnh.param<std::string>("wrist_commands_topic", "wrist_motor_node/commands_written"), 100,
        &DemoMonitor::onWristCommand, this));
    subs_.push_back(nh.subscribe(pnh.param<std::string>("done_topic", "leap_motion/replay_done"), 1,
                                 &DemoMonitor::onDone, this));
    timer_ = nh.createWallTimer(ros::WallDuration(0.05), &DemoMonitor::onTimer, this);
    std::printf("[demo] waiting for the replay...\n");
    std::fflush(stdout);
  }

 private:
  void onTruth(const sign_hand::GroundTruth& gt) {
    // A posture reported inside a gesture is spurious: the gesture span is "" for postures.
    truth_.push_back({gt.first_frame_id, gt.last_frame_id,
                      gt.kind == sign_hand::GroundTruth::KIND_STATIC ? gt.label : std::string()});
    if (gt.kind == sign_hand::GroundTruth::KIND_DYNAMIC)
      gesture_truth_.push_back({gt.first_frame_id, gt.last_frame_id, gt.label});
    truth_stamps_.push_back(gt.header.stamp);
    truth_is_gesture_.push_back(gt.kind == sign_hand::GroundTruth::KIND_DYNAMIC);
    if (!start_) start_ = gt.header.stamp;
  }

  void onPrediction(const sign_hand::Prediction& p) {
    if (p.kind == sign_hand::Prediction::KIND_MANUAL) return;
    if (p.kind == sign_hand::Prediction::KIND_DYNAMIC) {
      gesture_events_.push_back({p.first_frame_id, p.last_frame_id, p.label});
      gesture_sources_.push_back(p.source_frame_id);
      pending_.push_back({p, ros::WallTime::now()});
      return;
    }
    events_.push_back({p.source_frame_id, p.label, static_cast<bool>(p.rejected)});
    if (p.rejected) {
      std::printf("[demo] %8.3f s  (held posture rejected: confidence %.2f below threshold)\n",
                  elapsed(p.header.stamp), p.confidence);
      std::fflush(stdout);
      return;
    }
    pending_.push_back({p, ros::WallTime::now()});
  }

  void onHandCommand(const sign_hand::MotorCommand& c) {
    onCommand(c, hand_commands_, hand_latency_ms_, hand_played_);
  }
  void onWristCommand(const sign_hand::MotorCommand& c) {
    onCommand(c, wrist_commands_, wrist_latency_ms_, wrist_played_);
  }

  // What a gesture's trajectory wrote: how many commands, and the range of the first target.
  struct Played {
    int commands = 0;
    float lo = 1.0f, hi = 0.0f;
  };

  void onCommand(const sign_hand::MotorCommand& c,
                 std::map<std::int64_t, sign_hand::MotorCommand>& store,
                 std::vector<double>& latency, std::map<std::int64_t, Played>& played) {
    if (c.source_frame_id < 0 || c.source_stamp.isZero()) return;
    Played& pl = played[c.source_frame_id];
    ++pl.commands;
    if (!c.targets.empty()) {
      pl.lo = std::min(pl.lo, c.targets[0]);
      pl.hi = std::max(pl.hi, c.targets[0]);
    }
    // Only the first write caused by a recognition counts (retransmissions repeat it).
    if (!store.emplace(c.source_frame_id, c).second) return;
    latency.push_back((c.header.stamp - c.source_stamp).toSec() * 1e3);
  }

  void onDone(const std_msgs::Bool& b) {
    if (b.data && !done_) {
      done_ = true;
      done_at_ = ros::WallTime::now();
    }
  }

  double elapsed(const ros::Time& t) const { return start_ ? (t - *start_).toSec() : t.toSec(); }

  std::string truthAt(std::int64_t frame_id) const {
    for (const auto& s : truth_)
      if (frame_id >= s.first_frame_id && frame_id <= s.last_frame_id)
        return s.label.empty() ? "(transition)" : s.label;
    return "?";
  }

  static std::string targets(const sign_hand::MotorCommand* c) {
    if (!c) return "(none written)";
    std::string s;
    char buf[16];
    for (float v : c->targets) {
      std::snprintf(buf, sizeof buf, "%s%.2f", s.empty() ? "" : " ", v);
      s += buf;
    }
    return s;
  }

  std::string gestureTruth(const sign_hand::Prediction& p) const {
    const auto s = sign_hand::eval::scoreSpotting(gesture_truth_,
                                                  {{p.first_frame_id, p.last_frame_id, p.label}});
    if (s.correct) return p.label;
    for (const auto& t : gesture_truth_)
      if (std::min(p.last_frame_id, t.last_frame_id) >=
          std::max(p.first_frame_id, t.first_frame_id))
        return t.label;
    return "(no gesture)";
  }

  void printGesture(const PendingLine& l) {
    const auto& p = l.prediction;
    const Played none;
    const auto h = hand_played_.find(p.source_frame_id);
    const auto w = wrist_played_.find(p.source_frame_id);
    const Played& hp = h != hand_played_.end() ? h->second : none;
    const Played& wp = w != wrist_played_.end() ? w->second : none;
    const std::string truth = gestureTruth(p);
    std::printf(
        "[demo] %8.3f s  gesture %-5s conf %.2f  frames %ld..%ld  trajectory: %d hand commands, %d "
        "wrist "
        "commands (wrist %.2f..%.2f)  truth %s %s\n",
        elapsed(p.header.stamp), p.label.c_str(), p.confidence, static_cast<long>(p.first_frame_id),
        static_cast<long>(p.last_frame_id), hp.commands, wp.commands, wp.commands ? wp.lo : 0.f,
        wp.commands ? wp.hi : 0.f, truth.c_str(), truth == p.label ? "ok" : "MISMATCH");
  }

  void flushLines(bool force) {
    const ros::WallTime now = ros::WallTime::now();
    while (!pending_.empty()) {
      PendingLine& l = pending_.front();
      if (l.prediction.kind == sign_hand::Prediction::KIND_DYNAMIC) {
        // Give the trajectory time to play (4-6 s) before describing it.
        if (!force && (now - l.arrived).toSec() < gesture_line_delay_) break;
        printGesture(l);
        pending_.erase(pending_.begin());
        continue;
      }
      const auto h = hand_commands_.find(l.prediction.source_frame_id);
      const auto w = wrist_commands_.find(l.prediction.source_frame_id);
      const bool complete = h != hand_commands_.end() && w != wrist_commands_.end();
      if (!complete && !force && (now - l.arrived).toSec() < line_timeout_) break;
      const sign_hand::MotorCommand* hc = h != hand_commands_.end() ? &h->second : nullptr;
      const sign_hand::MotorCommand* wc = w != wrist_commands_.end() ? &w->second : nullptr;
      const std::string truth = truthAt(l.prediction.source_frame_id);
      char latency[48] = "latency n/a";
      if (hc)
        std::snprintf(latency, sizeof latency, "latency %.1f ms",
                      (hc->header.stamp - hc->source_stamp).toSec() * 1e3);
      std::printf(
          "[demo] %8.3f s  posture %-3s conf %.2f  fingers [%s]  wrist [%s]  %s  truth %s %s\n",
          elapsed(l.prediction.header.stamp), l.prediction.label.c_str(), l.prediction.confidence,
          targets(hc).c_str(), targets(wc).c_str(), latency, truth.c_str(),
          truth == l.prediction.label ? "ok" : "MISMATCH");
      pending_.erase(pending_.begin());
    }
    std::fflush(stdout);
  }

  void onTimer(const ros::WallTimerEvent&) {
    flushLines(false);
    if (done_ && !summarised_ && (ros::WallTime::now() - done_at_).toSec() >= drain_time_) {
      flushLines(true);
      summarise();
      summarised_ = true;
      if (exit_when_done_) ros::shutdown();
    }
  }

  // The first command written on either board for a recognition (its source frame), if any.
  std::optional<ros::Time> firstWrite(std::int64_t source) const {
    std::optional<ros::Time> t;
    for (const auto* store : {&hand_commands_, &wrist_commands_}) {
      const auto it = store->find(source);
      if (it != store->end() && (!t || it->second.header.stamp < *t)) t = it->second.header.stamp;
    }
    return t;
  }

  // Posture: from the first frame of the signed hold (its ground-truth span) to the first
  // command on the serial port. Gesture: from its last frame (the next span's first frame
  // stamp, one frame later) to the first trajectory command.
  void userLatencies(LatencyStats* posture, LatencyStats* gesture) const {
    std::vector<double> p_ms, g_ms;
    for (std::size_t k = 0; k < truth_.size(); ++k) {
      if (truth_[k].label.empty()) continue;
      for (const auto& e : events_) {
        if (e.rejected || e.source_frame_id < truth_[k].first_frame_id ||
            e.source_frame_id > truth_[k].last_frame_id)
          continue;
        if (const auto w = firstWrite(e.source_frame_id))
          p_ms.push_back((*w - truth_stamps_[k]).toSec() * 1e3);
        break;
      }
    }
    for (std::size_t r = 0; r < gesture_events_.size(); ++r) {
      std::int64_t best = 0;
      std::size_t best_k = 0;
      for (std::size_t k = 0; k + 1 < truth_.size(); ++k) {
        const std::int64_t ov =
            std::min(gesture_events_[r].last_frame_id, truth_[k].last_frame_id) -
            std::max(gesture_events_[r].first_frame_id, truth_[k].first_frame_id);
        if (truth_is_gesture_[k] && ov > best) {
          best = ov;
          best_k = k;
        }
      }
      if (best <= 0) continue;
      if (const auto w = firstWrite(gesture_sources_[r]))
        g_ms.push_back((*w - truth_stamps_[best_k + 1]).toSec() * 1e3);
    }
    *posture = sign_hand::eval::latencyStats(p_ms);
    *gesture = sign_hand::eval::latencyStats(g_ms);
  }

  void summarise() {
    const sign_hand::eval::SessionScore s = sign_hand::eval::scoreSession(truth_, events_);
    LatencyStats from_hold, from_gesture_end;
    userLatencies(&from_hold, &from_gesture_end);
    const LatencyStats hand = sign_hand::eval::latencyStats(hand_latency_ms_);
    const LatencyStats wrist = sign_hand::eval::latencyStats(wrist_latency_ms_);
    const sign_hand::eval::SpottingScore g =
        sign_hand::eval::scoreSpotting(gesture_truth_, gesture_events_);
    std::string gesture_lines;
    if (!gesture_truth_.empty() || !gesture_events_.empty()) {
      std::string ge, gr;
      for (const auto& l : g.expected) ge += (ge.empty() ? "" : " ") + l;
      for (const auto& l : g.recognised) gr += (gr.empty() ? "" : " ") + l;
      char gbuf[1024];
      std::snprintf(gbuf, sizeof gbuf,
                    "gestures expected   : %s\n"
                    "gestures recognised : %s\n"
                    "gestures %d: correct %d, wrong %d, missed %d; false alarms %d, duplicates %d\n"
                    "spotting_precision_percent: %.2f\n"
                    "spotting_recall_percent: %.2f\n"
                    "gestures: %d\n"
                    "gestures_correct: %d\n"
                    "gesture end -> serial latency: median %.0f ms, p99 %.0f ms over %zu gestures\n"
                    "gesture_latency_p99_ms: %.1f\n",
                    ge.c_str(), gr.c_str(), g.spans, g.correct, g.wrong, g.missed, g.false_alarms,
                    g.duplicates, g.precisionPercent(), g.recallPercent(), g.spans, g.correct,
                    from_gesture_end.median, from_gesture_end.p99, from_gesture_end.count,
                    from_gesture_end.p99);
      gesture_lines = gbuf;
    }
    std::string expected, recognised;
    for (const auto& l : s.expected) expected += (expected.empty() ? "" : " ") + l;
    for (const auto& l : s.recognised) recognised += (recognised.empty() ? "" : " ") + l;
    char buf[4096];
    std::snprintf(
        buf, sizeof buf,
        "==================== demo summary ====================\n"
        "expected   : %s\n"
        "recognised : %s\n"
        "postures %d: correct %d, wrong %d, rejected %d, missed %d; spurious %d, duplicates %d\n"
        "frame -> serial latency (hand):  median %.2f ms, p99 %.2f ms, max %.2f ms over %zu "
        "commands\n"
        "frame -> serial latency (wrist): median %.2f ms, p99 %.2f ms, max %.2f ms over %zu "
        "commands\n"
        "signed hold start -> serial latency: median %.0f ms, p99 %.0f ms over %zu postures\n"
        "accuracy_percent: %.2f\n"
        "postures: %d\n"
        "correct: %d\n"
        "rejected: %d\n"
        "latency_median_ms: %.3f\n"
        "latency_p99_ms: %.3f\n"
        "spurious: %d\n"
        "hold_latency_median_ms: %.1f\n"
        "hold_latency_p99_ms: %.1f\n"
        "%s"
        "======================================================\n",
        expected.c_str(), recognised.c_str(), s.spans, s.correct, s.wrong, s.rejected, s.missed,
        s.spurious, s.duplicates, hand.median, hand.p99, hand.max, hand.count, wrist.median,
        wrist.p99, wrist.max, wrist.count, from_hold.median, from_hold.p99, from_hold.count,
        s.accuracyPercent(), s.spans, s.correct, s.rejected, hand.median, hand.p99, s.spurious,
        from_hold.median, from_hold.p99, gesture_lines.c_str());
    // Every line carries the [demo] prefix, so scripts/demo.sh can pick the demo's own output
    // out of roslaunch's.
    std::string text(buf);
    std::string prefixed;
    for (std::size_t start = 0; start < text.size();) {
      const std::size_t end = text.find('\n', start);
      prefixed += "[demo] " + text.substr(start, end - start) + "\n";
      start = end + 1;
    }
    std::fputs(prefixed.c_str(), stdout);
    std::fflush(stdout);
    if (!summary_file_.empty()) {
      std::ofstream out(summary_file_);
      out << buf;
      if (!out) ROS_ERROR("demo_monitor: cannot write %s", summary_file_.c_str());
    }
  }

  std::vector<ros::Subscriber> subs_;
  ros::WallTimer timer_;
  double drain_time_ = 1.5;
  double line_timeout_ = 0.5;
  double gesture_line_delay_ = 6.0;
  std::string summary_file_;
  bool exit_when_done_ = true;

  std::optional<ros::Time> start_;
  std::vector<sign_hand::eval::TruthSpan> truth_;
  std::vector<sign_hand::eval::RecognitionEvent> events_;
  std::vector<sign_hand::eval::FrameSpan> gesture_truth_, gesture_events_;
  std::map<std::int64_t, Played> hand_played_, wrist_played_;
  std::vector<PendingLine> pending_;
  std::map<std::int64_t, sign_hand::MotorCommand> hand_commands_;
  std::map<std::int64_t, sign_hand::MotorCommand> wrist_commands_;
  std::vector<double> hand_latency_ms_;
  std::vector<double> wrist_latency_ms_;
  std::vector<ros::Time> truth_stamps_;  // header stamp (first frame) of each truth span
  std::vector<bool> truth_is_gesture_;
  std::vector<std::int64_t> gesture_sources_;  // source_frame_id of each reported gesture
  bool done_ = false;
  bool summarised_ = false;
  ros::WallTime done_at_;
};

}  // namespace

int main(int argc, char** argv) {
  ros::init(argc, argv, "demo_monitor");
  ros::NodeHandle nh;
  ros::NodeHandle pnh("~");
  DemoMonitor monitor(nh, pnh);
  ros::spin();
  return 0;
}
