// What the node tests share about /diagnostics: a thread-safe record of every status that
// arrived, asked by node name and task ("<node>: <task>" is diagnostic_updater's naming).
#pragma once

#include <diagnostic_msgs/DiagnosticArray.h>

#include <mutex>
#include <string>
#include <vector>

namespace sign_hand_test {

class DiagnosticsLog {
 public:
  void add(const diagnostic_msgs::DiagnosticArray& array) {
    std::lock_guard<std::mutex> lock(mutex_);
    for (const auto& s : array.status) statuses_.push_back(s);
  }

  // The levels of the statuses whose name starts with `node` and contains `task`, in
  // arrival order.
  std::vector<int> levels(const std::string& node, const std::string& task = "") {
    std::lock_guard<std::mutex> lock(mutex_);
    std::vector<int> out;
    for (const auto& s : statuses_)
      if (s.name.rfind(node, 0) == 0 && s.name.find(task) != std::string::npos)
        out.push_back(s.level);
    return out;
  }

  // Whether any status whose name contains `part` was ever at `level`.
  bool seen(const std::string& part, int level) {
    std::lock_guard<std::mutex> lock(mutex_);
    for (const auto& s : statuses_)
      if (s.name.find(part) != std::string::npos && s.level == level) return true;
    return false;
  }

  // The latest value of `key` in a status whose name starts with `node`; "" if none.
  std::string value(const std::string& node, const std::string& key) {
    std::lock_guard<std::mutex> lock(mutex_);
    for (auto it = statuses_.rbegin(); it != statuses_.rend(); ++it)
      if (it->name.rfind(node, 0) == 0)
        for (const auto& kv : it->values)
          if (kv.key == key) return kv.value;
    return "";
  }

 private:
  std::mutex mutex_;
  std::vector<diagnostic_msgs::DiagnosticStatus> statuses_;
};

}  // namespace sign_hand_test
