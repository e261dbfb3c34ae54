#include "pty_bridge.h"

#include "sign_hand/actuate/pty_link.h"

#include <chrono>

namespace sign_hand::firmware_sim {
namespace {

constexpr std::uint64_t kStepCycles = AvrBoard::kFrequency / 1000;  // 1 ms

}  // namespace

PtyBridge::PtyBridge(AvrBoard& board, std::string link) : board_(board), link_(std::move(link)) {}

PtyBridge::~PtyBridge() { stop(); }

bool PtyBridge::start(std::string& error) {
  if (!port_.open(error)) return false;
  slave_path_ = port_.slavePath();
  if (!link_.empty() && !actuate::replaceSymlink(slave_path_, link_, error)) return false;
  running_ = true;
  thread_ = std::thread(&PtyBridge::run, this);
  return true;
}

void PtyBridge::stop() {
  if (running_.exchange(false) && thread_.joinable()) thread_.join();
  if (!link_.empty() && !slave_path_.empty()) actuate::removeSymlinkTo(link_, slave_path_);
  port_.close();
}

void PtyBridge::post(Task task) {
  std::lock_guard<std::mutex> lock(mutex_);
  tasks_.push_back(std::move(task));
}

void PtyBridge::cutLink(double seconds) {
  post([this, seconds](AvrBoard& b) {
    cut_until_cycle_ = b.cycle() + static_cast<std::uint64_t>(seconds * AvrBoard::kFrequency);
  });
}

void PtyBridge::injectGarbage(std::vector<std::uint8_t> bytes) {
  post([bytes](AvrBoard& b) { b.write(bytes); });
}

void PtyBridge::run() {
  using Clock = std::chrono::steady_clock;
  const Clock::time_point wall0 = Clock::now();
  const std::uint64_t cycle0 = board_.cycle();
  std::uint8_t buf[256];
  while (running_) {
    std::vector<Task> tasks;
    {
      std::lock_guard<std::mutex> lock(mutex_);
      tasks.swap(tasks_);
    }
    for (Task& t : tasks) t(board_);
    if (!board_.run(kStepCycles)) {
      failure_ = board_.error();
      failed_ = true;
      return;
    }
    const bool cut = board_.cycle() < cut_until_cycle_;
    std::vector<std::uint8_t> out = board_.takeOutput();
    if (!out.empty() && !cut) port_.write(out.data(), out.size(), std::chrono::milliseconds(50));
    if (on_step_) on_step_(board_);

    // Pace: wait (reading the pty meanwhile) until the wall clock reaches the simulated time.
    const double sim_s = static_cast<double>(board_.cycle() - cycle0) / AvrBoard::kFrequency;
    while (running_) {
      const double wall_s = std::chrono::duration<double>(Clock::now() - wall0).count();
      lag_ = wall_s - sim_s;
      const double ahead = sim_s - wall_s;
      const auto wait = std::chrono::milliseconds(ahead > 0 ? static_cast<int>(ahead * 1000) : 0);
      const actuate::IoResult r = port_.read(buf, sizeof(buf), wait);
      if (r.status == actuate::IoStatus::kOk && r.bytes > 0) {
        if (board_.cycle() >= cut_until_cycle_) board_.write(buf, r.bytes);
        continue;  // more may be waiting; deliver before simulating on
      }
      if (ahead <= 0.0005) break;
    }
  }
}

}  // namespace sign_hand::firmware_sim
