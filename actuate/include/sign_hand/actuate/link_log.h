// Logging seam for the actuation code: core has no ROS, so callers inject where messages go
// (rosconsole in the nodes, a vector in tests). Hardware errors repeat at the retry rate, so
// the throttle below keeps one line per period and says how many were swallowed.
#pragma once

#include <chrono>
#include <functional>
#include <map>
#include <mutex>
#include <string>

namespace sign_hand::actuate {

enum class LogLevel { kDebug, kInfo, kWarn, kError };
using LogFn = std::function<void(LogLevel, const std::string&)>;

class LogThrottle {
 public:
  explicit LogThrottle(std::chrono::steady_clock::duration period = std::chrono::seconds(5))
      : period_(period) {}

  // Forwards `message` to `log` unless `key` was logged within the period; a forwarded
  // message carries the number of suppressed ones since the last. Thread-safe.
  void log(const LogFn& log, LogLevel level, const std::string& key, const std::string& message);
  // Forgets `key`, so its next message is printed at once (after the condition cleared).
  void reset(const std::string& key);

 private:
  struct Entry {
    std::chrono::steady_clock::time_point last;
    std::size_t suppressed = 0;
  };
  std::chrono::steady_clock::duration period_;
  std::mutex mutex_;
  std::map<std::string, Entry> entries_;
};

}  // namespace sign_hand::actuate
