// bench_firmware: the firmware's timing on simavr's cycle-exact ATmega328P at 16 MHz.
//   1. Cycles to handle one frame: from the USART receive interrupt of the frame's last byte to
//      the first reply byte written to UDR0, per message type, worst case over many frames
//      (including frames right after noise that makes the decoder rescan).
//   2. 120 set_fingers commands per second: all answered? CPU busy fraction; pulse-width error.
//   3. Command-to-pulse latency, slew limit off: from the frame's first byte entering the UART
//      to the rising edge of the first pulse with the new width; in simulated time, and end to
//      end through a real pty (frame written to the pty -> edge), paced to the wall clock.
// Usage: bench_firmware [hand.elf] [wrist.elf]   (defaults: the build's images)
#include <fcntl.h>
#include <termios.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <random>
#include <string>
#include <thread>
#include <vector>

#include "avr_board.h"
#include "pty_bridge.h"
#include "sim_link.h"

namespace {

using namespace sign_hand::actuate;
using namespace sign_hand::firmware_sim;

constexpr double kF = AvrBoard::kFrequency;

struct Summary {
  double min = 0, median = 0, p99 = 0, max = 0;
};
Summary summarise(std::vector<double> v) {
  Summary s;
  if (v.empty()) return s;
  std::sort(v.begin(), v.end());
  s.min = v.front();
  s.max = v.back();
  s.median = v[v.size() / 2];
  s.p99 = v[std::min(v.size() - 1, static_cast<std::size_t>(v.size() * 0.99))];
  return s;
}

bool load(AvrBoard& board, const std::string& elf, int channels) {
  std::string error;
  if (!board.load(elf, channels, error)) {
    std::fprintf(stderr, "%s\n", error.c_str());
    return false;
  }
  return board.runSeconds(0.01);
}

// One simulated board and its link, loaded and running, as every part of the bench uses it.
struct BenchBoard {
  AvrBoard board;
  SimLink link{board};
  std::uint8_t seq = 0;
  Reply reply;

  bool open(const std::string& elf, int channels) { return load(board, elf, channels); }
  bool transact(const Frame& frame) { return link.transact(frame, reply); }
  void enable() { transact(makeEnable(seq++, true)); }
  // Pulses jump straight to a new width, so a latency measures the firmware, not the slew.
  void slewOff(int channels) {
    ChannelCalibration fast;
    fast.slew_us_per_s = 0;
    for (int c = 0; c < channels; ++c)
      transact(makeSetCalibration(seq++, static_cast<std::uint8_t>(c), fast));
  }
};

// Cycles from the last byte's receive interrupt to the first reply byte, for `frames`.
std::vector<double> handlingCycles(AvrBoard& board, SimLink& link,
                                   const std::function<std::vector<std::uint8_t>(int)>& make,
                                   int frames, std::size_t reply_bytes) {
  std::vector<std::uint64_t> isr, tx;
  board.onRxInterrupt([&](std::uint64_t c) { isr.push_back(c); });
  board.onTxByte([&](std::uint8_t, std::uint64_t c) { tx.push_back(c); });
  std::vector<double> out;
  for (int i = 0; i < frames; ++i) {
    const std::vector<std::uint8_t> bytes = make(i);
    isr.clear();
    tx.clear();
    link.sendRaw(bytes, 0.1);
    board.runSeconds(0.005);
    // The frame is the last thing sent, its answer (reply_bytes long) the last thing received.
    if (!isr.empty() && tx.size() >= reply_bytes) {
      const std::uint64_t last_isr = isr.back();
      const std::uint64_t first_tx = tx[tx.size() - reply_bytes];
      if (first_tx > last_isr) out.push_back(static_cast<double>(first_tx - last_isr));
    }
    board.takeOutput();
  }
  board.onRxInterrupt({});
  board.onTxByte({});
  return out;
}

void printCycles(const char* what, const std::vector<double>& v) {
  const Summary s = summarise(v);
  std::printf("  %-44s n=%4zu  median %6.0f  max %6.0f cycles  (max %7.1f us)\n", what, v.size(),
              s.median, s.max, s.max / kF * 1e6);
}

}  // namespace

int main(int argc, char** argv) {
  const std::string hand_elf = argc > 1 ? argv[1] : firmwareImage("hand");
  const std::string wrist_elf = argc > 2 ? argv[2] : firmwareImage("wrist");
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> unit(0, 1);
  auto randomFingers = [&]() {
    std::vector<double> t(5);
    for (double& x : t) x = unit(rng);
    return t;
  };

  std::printf("bench_firmware: %s, %s on simavr atmega328p @ %.0f MHz\n", hand_elf.c_str(),
              wrist_elf.c_str(), kF / 1e6);
  std::printf("1. cycles from the last byte's RX interrupt to the first reply byte:\n");
  {
    BenchBoard b;
    if (!b.open(hand_elf, 5)) return 1;
    AvrBoard& board = b.board;
    SimLink& link = b.link;
    std::uint8_t& seq = b.seq;
    printCycles(
        "enable (hand board)",
        handlingCycles(
            board, link, [&](int) { return encodeFrame(makeEnable(seq++, true)); }, 200, 9));
    printCycles("set_fingers (hand board)",
                handlingCycles(
                    board, link,
                    [&](int) {
                      return encodeFrame(makeSetTargets(seq++, JointGroup::kHand, randomFingers()));
                    },
                    500, 9));
    printCycles("ping",
                handlingCycles(
                    board, link, [&](int) { return encodeFrame(makePing(seq++)); }, 200, 9));
    printCycles("get_status (26-byte reply)",
                handlingCycles(
                    board, link, [&](int) { return encodeFrame(makeGetStatus(seq++)); }, 200, 33));
    // Noise whose false sync pairs make the decoder rescan when the real frame completes it.
    printCycles("set_fingers after a false A5 5A candidate",
                handlingCycles(
                    board, link,
                    [&](int) {
                      std::vector<std::uint8_t> b = {kSync0, kSync1, 0x11, 0x01, 0x0A,
                                                     kSync0, kSync1, 0x22, 0x01, 0x0A};
                      const std::vector<std::uint8_t> f =
                          encodeFrame(makeSetTargets(seq++, JointGroup::kHand, randomFingers()));
                      b.insert(b.end(), f.begin(), f.end());
                      return b;
                    },
                    300, 9));
    ChannelCalibration cal;
    printCycles(
        "set_calibration (+3.4 ms/changed byte on a chip)",
        handlingCycles(
            board, link,
            [&](int i) {
              cal.min_us = static_cast<std::uint16_t>(900 + i % 50);
              return encodeFrame(makeSetCalibration(seq++, static_cast<std::uint8_t>(i % 5), cal));
            },
            20, 9));
  }
  {
    BenchBoard b;
    if (!b.open(wrist_elf, 1)) return 1;
    b.enable();
    AvrBoard& board = b.board;
    SimLink& link = b.link;
    std::uint8_t& seq = b.seq;
    printCycles("set_wrist (wrist board)",
                handlingCycles(
                    board, link,
                    [&](int) {
                      return encodeFrame(makeSetTargets(seq++, JointGroup::kWrist, {unit(rng)}));
                    },
                    500, 9));
  }

  std::printf("2. 120 set_fingers per second for 10 s (simulated), each waiting for its ACK:\n");
  {
    BenchBoard b;
    if (!b.open(hand_elf, 5)) return 1;
    b.enable();
    AvrBoard& board = b.board;
    const std::vector<double> hold = {0.1, 0.3, 0.5, 0.7, 0.9};
    b.transact(makeSetTargets(b.seq++, JointGroup::kHand, hold));
    board.runSeconds(1.0);  // slew settles
    double worst_err = 0;
    std::uint64_t pulses = 0;
    board.onPulse([&](int c, const Pulse& p) {
      const double expected = (1000 + 1000 * hold[c]) * kF / 1e6;
      worst_err = std::max(worst_err, std::fabs(static_cast<double>(p.width()) - expected));
      ++pulses;
    });
    const std::uint64_t c0 = board.cycle(), s0 = board.sleepingCycles();
    int acked = 0, sent = 0;
    const double period = 1.0 / 120;
    for (int i = 0; i < 1200; ++i) {
      const double slot_end = (board.cycle() - c0) / kF + period;
      ++sent;
      // The same targets every time: the pulses must not move while frames arrive.
      if (b.transact(makeSetTargets(b.seq++, JointGroup::kHand, hold)) && b.reply.ack) ++acked;
      const double left = (c0 / kF + slot_end) - board.seconds();
      if (left > 0) board.runSeconds(left);
    }
    const double busy =
        1.0 - static_cast<double>(board.sleepingCycles() - s0) / (board.cycle() - c0);
    std::printf(
        "  %d of %d acknowledged; CPU awake %.1f %% of the time; %llu pulses, worst width error "
        "%.0f cycles (%.2f us, one tick = 8)\n",
        acked, sent, busy * 100, static_cast<unsigned long long>(pulses), worst_err,
        worst_err / kF * 1e6);
  }

  std::printf("3. command -> first pulse with the new width (slew limit off):\n");
  {
    BenchBoard b;
    if (!b.open(hand_elf, 5)) return 1;
    b.slewOff(5);
    b.enable();
    AvrBoard& board = b.board;
    std::uint8_t& seq = b.seq;
    std::vector<double> sim_ms, last_ms;
    std::uniform_real_distribution<double> phase(0, 0.02);
    for (int i = 0; i < 200; ++i) {
      board.runSeconds(0.05 + phase(rng));
      std::vector<double> t = randomFingers();
      std::vector<std::uint64_t> want(5);
      for (int c = 0; c < 5; ++c)
        want[c] =
            static_cast<std::uint64_t>(std::lround((1000 + 1000 * toWire(t[c]) / 10000.0) * 16));
      const std::uint64_t sent_at = board.cycle();
      std::uint64_t first = 0, all = 0;
      int got = 0;
      board.onPulse([&](int c, const Pulse& p) {
        if (p.rise < sent_at || want[c] == 0) return;
        if (std::llabs(static_cast<long long>(p.width()) - static_cast<long long>(want[c])) > 8)
          return;
        if (!first) first = p.rise;
        want[c] = 0;
        if (++got == 5) all = p.rise;
      });
      b.transact(makeSetTargets(seq++, JointGroup::kHand, t));
      board.runSeconds(0.05);
      board.onPulse({});
      if (first) sim_ms.push_back((first - sent_at) / kF * 1e3);
      if (all) last_ms.push_back((all - sent_at) / kF * 1e3);
    }
    const Summary first_ch = summarise(sim_ms), all_ch = summarise(last_ms);
    std::printf(
        "  simulated time, n=%zu: first channel median %.2f ms, max %.2f ms; all five channels "
        "median %.2f ms, max %.2f ms\n",
        sim_ms.size(), first_ch.median, first_ch.max, all_ch.median, all_ch.max);
    std::printf(
        "  (the frame takes 17 bytes x 93.5 us = 1.59 ms in simavr, which times 11 bits a byte; "
        "pulses repeat every 20 ms)\n");
  }
  {
    BenchBoard b;
    if (!b.open(hand_elf, 5)) return 1;
    b.slewOff(5);
    b.enable();
    AvrBoard& board = b.board;
    std::uint8_t& seq = b.seq;
    PtyBridge bridge(board, "");
    using Clock = std::chrono::steady_clock;
    std::atomic<std::uint64_t> want{0};
    std::atomic<bool> seen{false};
    std::atomic<double> edge_wall{0};
    const Clock::time_point t0 = Clock::now();
    board.onPulse([&](int c, const Pulse& p) {
      if (c != 0 || seen || !want) return;
      if (std::llabs(static_cast<long long>(p.width()) - static_cast<long long>(want.load())) > 8)
        return;
      // This callback runs when the falling edge is simulated; the rise was width earlier.
      edge_wall = std::chrono::duration<double>(Clock::now() - t0).count() - p.width() / kF;
      seen = true;
    });
    std::string error;
    if (!bridge.start(error)) {
      std::fprintf(stderr, "%s\n", error.c_str());
      return 1;
    }
    const int fd = ::open(bridge.slavePath().c_str(), O_RDWR | O_NOCTTY | O_NONBLOCK);
    termios tio{};
    ::tcgetattr(fd, &tio);
    ::cfmakeraw(&tio);
    ::tcsetattr(fd, TCSANOW, &tio);
    std::vector<double> wall_ms;
    std::uniform_real_distribution<double> phase(0, 0.02);
    for (int i = 0; i < 40; ++i) {
      std::this_thread::sleep_for(std::chrono::duration<double>(0.06 + phase(rng)));
      const double t = 0.05 + 0.9 * unit(rng);
      seen = false;
      want = static_cast<std::uint64_t>(std::lround((1000 + 1000 * toWire(t) / 10000.0) * 16));
      const std::vector<std::uint8_t> f =
          encodeFrame(makeSetTargets(seq++, JointGroup::kHand, {t, 0.5, 0.5, 0.5, 0.5}));
      const double written = std::chrono::duration<double>(Clock::now() - t0).count();
      if (::write(fd, f.data(), f.size()) != static_cast<ssize_t>(f.size())) break;
      const Clock::time_point until = Clock::now() + std::chrono::milliseconds(200);
      while (!seen && Clock::now() < until)
        std::this_thread::sleep_for(std::chrono::microseconds(200));
      std::uint8_t drain[64];
      // The board's ACKs are not measured here; drain them so the pty never fills.
      while (::read(fd, drain, sizeof(drain)) > 0) {
      }
      if (seen) wall_ms.push_back((edge_wall - written) * 1e3);
    }
    ::close(fd);
    const double lag = bridge.lag();
    bridge.stop();
    const Summary s = summarise(wall_ms);
    std::printf(
        "  through a pty, wall clock, n=%zu: median %.2f ms, max %.2f ms (simulation lag at the "
        "end %.2f ms)\n",
        wall_ms.size(), s.median, s.max, lag * 1e3);
  }
  std::printf(
      "At 120 commands/s a command arrives every 8.33 ms; the pulses repeat every 20 ms (50 Hz "
      "servos).\n");
  return 0;
}
