// What the node tests share: a thread-safe record of MotorCommand messages from one topic,
// comparison of targets at the wire's resolution, and waiting on a condition with a generous
// deadline (never a timing assertion: a loaded machine may be slow, not wrong).
#pragma once

#include <ros/ros.h>

#include <cmath>
#include <functional>
#include <mutex>
#include <vector>

#include "sign_hand/MotorCommand.h"

namespace sign_hand_test {

using Targets = std::vector<float>;

struct Topic {
  std::mutex mutex;
  std::vector<sign_hand::MotorCommand> messages;
  void add(const sign_hand::MotorCommand& m) {
    std::lock_guard<std::mutex> lock(mutex);
    messages.push_back(m);
  }
  std::vector<sign_hand::MotorCommand> copy() {
    std::lock_guard<std::mutex> lock(mutex);
    return messages;
  }
  std::size_t size() {
    std::lock_guard<std::mutex> lock(mutex);
    return messages.size();
  }
  // Distinct commands from index `from` on: a retransmission repeats the sequence number.
  std::size_t distinctSince(std::size_t from) {
    std::lock_guard<std::mutex> lock(mutex);
    std::size_t n = 0;
    for (std::size_t i = from; i < messages.size(); ++i)
      if (i == from || messages[i].sequence != messages[i - 1].sequence) ++n;
    return n;
  }
};

// Equal at the wire's resolution (positions travel as 1/10000 steps).
inline bool same(const Targets& a, const Targets& b) {
  if (a.size() != b.size()) return false;
  for (std::size_t i = 0; i < a.size(); ++i)
    if (std::fabs(a[i] - b[i]) > 1e-4) return false;
  return true;
}

inline bool waitFor(const std::function<bool()>& condition, double seconds = 20.0) {
  const ros::WallTime end = ros::WallTime::now() + ros::WallDuration(seconds);
  while (ros::ok() && ros::WallTime::now() < end) {
    if (condition()) return true;
    ros::WallDuration(0.01).sleep();
  }
  return condition();
}

// For a test that spins in its own thread (ros::spinOnce, no AsyncSpinner): spins until
// `condition` holds or `seconds` pass; true when it held.
inline bool spinUntil(const std::function<bool()>& condition, double seconds) {
  const ros::WallTime end = ros::WallTime::now() + ros::WallDuration(seconds);
  while (ros::ok() && !condition() && ros::WallTime::now() < end) {
    ros::spinOnce();
    ros::WallDuration(0.02).sleep();
  }
  return condition();
}

// Spins for `seconds`: what is still on its way (through the motor nodes and the emulators)
// arrives.
inline void spinFor(double seconds) {
  spinUntil([] { return false; }, seconds);
}

}  // namespace sign_hand_test
