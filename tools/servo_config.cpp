// servo_config: reads and sets a servo board's stored settings over its serial port (the
// firmware keeps them in EEPROM; docs/serial_protocol.md, set_calibration / set_link_timeout /
// get_status). Stop the board's motor node first: the port is opened exclusively.
//
//   servo_config PORT status
//   servo_config PORT calibrate CHANNEL MIN_US MAX_US [inverted] [SLEW_US_PER_S]
//   servo_config PORT link_timeout MS
//
//   e.g. servo_config /dev/ttyACM0 calibrate 2 1100 1900 inverted 1500
// Options: --baud N (default 115200). Exit status 0 when the board acknowledged.
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <thread>
#include <vector>

#include "sign_hand/actuate/frame_decoder.h"
#include "sign_hand/actuate/serial_protocol.h"
#include "sign_hand/actuate/termios_serial_port.h"

namespace {

using namespace sign_hand::actuate;

int usage() {
  std::fprintf(stderr,
               "usage: servo_config PORT status\n"
               "       servo_config PORT calibrate CHANNEL MIN_US MAX_US [inverted] [SLEW_US_PER_S]\n"
               "       servo_config PORT link_timeout MS\n"
               "options: --baud N (default 115200)\n");
  return 2;
}

bool number(const std::string& text, long lo, long hi, long& out, const char* what) {
  char* end = nullptr;
  out = std::strtol(text.c_str(), &end, 10);
  if (text.empty() || *end != '\0' || out < lo || out > hi) {
    std::fprintf(stderr, "servo_config: %s must be an integer in [%ld, %ld], not '%s'\n", what, lo, hi,
                 text.c_str());
    return false;
  }
  return true;
}

// Sends one frame and waits up to 0.5 s for its answer (the board may be writing EEPROM).
bool exchange(SerialPort& port, const Frame& frame, Frame& answer) {
  const std::vector<std::uint8_t> bytes = encodeFrame(frame);
  if (port.write(bytes.data(), bytes.size(), std::chrono::milliseconds(200)).status != IoStatus::kOk) return false;
  FrameDecoder decoder;
  const auto until = std::chrono::steady_clock::now() + std::chrono::milliseconds(500);
  std::uint8_t buf[128];
  while (std::chrono::steady_clock::now() < until) {
    const IoResult r = port.read(buf, sizeof(buf), std::chrono::milliseconds(50));
    if (r.status == IoStatus::kDisconnected || r.status == IoStatus::kError) return false;
    if (r.status != IoStatus::kOk) continue;
    for (const DecodeEvent& e : decoder.feed(buf, r.bytes))
      if (e.kind == DecodeEvent::Kind::kFrame && !e.frame.payload.empty() && e.frame.payload[0] == frame.seq) {
        answer = e.frame;
        return true;
      }
  }
  return false;
}

}  // namespace

int main(int argc, char** argv) {
  std::vector<std::string> args;
  long baud = 115200;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--baud" && i + 1 < argc) {
      if (!number(argv[++i], 1, 4000000, baud, "--baud")) return 2;
    } else {
      args.push_back(a);
    }
  }
  if (args.size() < 2) return usage();
  TermiosSerialPort port(args[0], static_cast<int>(baud));
  std::string error;
  if (!port.open(error)) {
    std::fprintf(stderr, "servo_config: %s\n", error.c_str());
    return 1;
  }
  // An Uno/Nano resets when its port opens; its bootloader listens for ~1.5 s.
  std::this_thread::sleep_for(std::chrono::milliseconds(2000));
  const std::uint8_t seq = 0x42;
  Frame request;
  const std::string& cmd = args[1];
  if (cmd == "status" && args.size() == 2) {
    request = makeGetStatus(seq);
  } else if (cmd == "calibrate" && (args.size() >= 5 && args.size() <= 7)) {
    long channel, min_us, max_us, slew = 2000;
    if (!number(args[2], 0, kMaxChannels - 1, channel, "CHANNEL") ||
        !number(args[3], kMinPulseUs, kMaxPulseUs, min_us, "MIN_US") ||
        !number(args[4], kMinPulseUs, kMaxPulseUs, max_us, "MAX_US"))
      return 2;
    ChannelCalibration cal;
    cal.min_us = static_cast<std::uint16_t>(min_us);
    cal.max_us = static_cast<std::uint16_t>(max_us);
    std::size_t next = 5;
    if (next < args.size() && args[next] == "inverted") {
      cal.flags = kCalInverted;
      ++next;
    }
    if (next < args.size() && !number(args[next++], 0, 65535, slew, "SLEW_US_PER_S")) return 2;
    if (next != args.size()) return usage();
    cal.slew_us_per_s = static_cast<std::uint16_t>(slew);
    if (!validCalibration(cal)) {
      std::fprintf(stderr, "servo_config: MIN_US must be below MAX_US\n");
      return 2;
    }
    request = makeSetCalibration(seq, static_cast<std::uint8_t>(channel), cal);
  } else if (cmd == "link_timeout" && args.size() == 3) {
    long ms;
    if (!number(args[2], 0, 65535, ms, "MS")) return 2;
    request = makeSetLinkTimeout(seq, static_cast<std::uint16_t>(ms));
  } else {
    return usage();
  }
  Frame answer;
  if (!exchange(port, request, answer)) {
    std::fprintf(stderr, "servo_config: no answer from %s (wrong port, baud rate, or firmware?)\n", args[0].c_str());
    return 1;
  }
  StatusReport s;
  Reply reply;
  if (parseStatus(answer, s)) {
    std::printf("flags 0x%02X (torque %s%s%s), reset cause 0x%02X, link timeout %u ms\n", s.flags,
                s.flags & kFlagEnabled ? "on" : "off", s.flags & kFlagLinkLost ? ", link lost" : "",
                s.flags & kFlagWatchdogReset ? ", watchdog reset" : "", s.reset_cause, s.link_timeout_ms);
    std::printf("frames %u, bad crc %u, bad length %u, garbage bytes %u, rx overruns %u\n", s.frames, s.bad_crc,
                s.bad_length, s.garbage_bytes, s.rx_overruns);
    for (int c = 0; c < s.channels; ++c) std::printf("channel %d pulse %.2f us\n", c, s.pulse_qus[c] / 4.0);
    return 0;
  }
  if (parseReply(answer, reply)) {
    if (reply.ack) {
      std::printf("acknowledged, stored in EEPROM\n");
      return 0;
    }
    std::fprintf(stderr, "servo_config: refused: %s\n", nackErrorName(reply.status));
    return 1;
  }
  std::fprintf(stderr, "servo_config: unexpected answer %s\n", messageTypeName(answer.type));
  return 1;
}
