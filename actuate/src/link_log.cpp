#include "sign_hand/actuate/link_log.h"

namespace sign_hand::actuate {

void LogThrottle::log(const LogFn& log, LogLevel level, const std::string& key,
                      const std::string& message) {
  if (!log) return;
  const auto now = std::chrono::steady_clock::now();
  std::size_t suppressed = 0;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    auto it = entries_.find(key);
    if (it != entries_.end() && now - it->second.last < period_) {
      ++it->second.suppressed;
      return;
    }
    Entry& e = entries_[key];
    suppressed = e.suppressed;
    e.last = now;
    e.suppressed = 0;
  }
  // Outside the lock: the sink may be slow (rosconsole to a file).
  if (suppressed == 0)
    log(level, message);
  else
    log(level, message + " (" + std::to_string(suppressed) + " similar messages suppressed)");
}

void LogThrottle::reset(const std::string& key) {
  std::lock_guard<std::mutex> lock(mutex_);
  entries_.erase(key);
}

}  // namespace sign_hand::actuate
