// servo_config: reads and sets a servo board's stored settings over its serial port (the
// firmware keeps them in EEPROM; docs/serial_protocol.md, set_calibration / set_link_timeout /
// get_status). Stop the board's motor node first: the port is opened exclusively.
//
//   servo_config PORT status
//   servo_config PORT calibrate CHANNEL MIN_US MAX_US [--inverted] [--slew US_PER_S]
//   servo_config PORT link_timeout MS
//
//   e.g. servo_config /dev/ttyACM0 calibrate 2 1100 1900 --inverted --slew 1500
// Options: --baud N (default 115200). Exit status 0 when the board acknowledged.
#include <CLI/CLI.hpp>

#include <chrono>
#include <cstdio>
#include <string>
#include <thread>
#include <vector>

#include "sign_hand/actuate/frame_decoder.h"
#include "sign_hand/actuate/serial_protocol.h"
#include "sign_hand/actuate/termios_serial_port.h"

namespace {

using namespace sign_hand::actuate;

// Sends one frame and waits up to 0.5 s for its answer (the board may be writing EEPROM).
bool exchange(SerialPort& port, const Frame& frame, Frame& answer) {
  const std::vector<std::uint8_t> bytes = encodeFrame(frame);
  if (port.write(bytes.data(), bytes.size(), std::chrono::milliseconds(200)).status !=
      IoStatus::kOk)
    return false;
  FrameDecoder decoder;
  const auto until = std::chrono::steady_clock::now() + std::chrono::milliseconds(500);
  std::uint8_t buf[128];
  while (std::chrono::steady_clock::now() < until) {
    const IoResult r = port.read(buf, sizeof(buf), std::chrono::milliseconds(50));
    if (r.status == IoStatus::kDisconnected || r.status == IoStatus::kError) return false;
    if (r.status != IoStatus::kOk) continue;
    for (const DecodeEvent& e : decoder.feed(buf, r.bytes))
      if (e.kind == DecodeEvent::Kind::kFrame && !e.frame.payload.empty() &&
          e.frame.payload[0] == frame.seq) {
        answer = e.frame;
        return true;
      }
  }
  return false;
}

// The request the command line asks for; the ranges are the protocol's (serial_protocol.h).
struct Request {
  std::string port;
  long baud = 115200;
  long channel = 0, min_us = 0, max_us = 0, slew = 2000, link_timeout_ms = 0;
  bool inverted = false;
  Frame frame;
};

void addCommands(CLI::App& app, Request& r) {
  app.add_option("PORT", r.port, "the board's serial device")->required();
  app.add_option("--baud", r.baud, "line rate")
      ->check(CLI::Range(1L, 4000000L))
      ->capture_default_str();
  app.require_subcommand(1);
  app.add_subcommand("status", "print the board's status report");
  CLI::App* cal = app.add_subcommand("calibrate", "store one channel's pulse range in EEPROM");
  cal->add_option("CHANNEL", r.channel)->required()->check(CLI::Range(0L, long{kMaxChannels - 1}));
  cal->add_option("MIN_US", r.min_us)
      ->required()
      ->check(CLI::Range(long{kMinPulseUs}, long{kMaxPulseUs}));
  cal->add_option("MAX_US", r.max_us)
      ->required()
      ->check(CLI::Range(long{kMinPulseUs}, long{kMaxPulseUs}));
  cal->add_flag("--inverted", r.inverted, "the channel's direction is reversed");
  cal->add_option("--slew", r.slew, "slew limit, us per s (0: none)")
      ->check(CLI::Range(0L, 65535L))
      ->capture_default_str();
  CLI::App* link = app.add_subcommand("link_timeout", "store the link-loss timeout in EEPROM");
  link->add_option("MS", r.link_timeout_ms)->required()->check(CLI::Range(0L, 65535L));
}

// The frame for the chosen subcommand (after parsing: CLI11 has checked the ranges).
void makeRequest(const CLI::App& app, Request& r) {
  const std::uint8_t seq = 0x42;
  if (app.got_subcommand("status")) {
    r.frame = makeGetStatus(seq);
  } else if (app.got_subcommand("calibrate")) {
    ChannelCalibration cal;
    cal.min_us = static_cast<std::uint16_t>(r.min_us);
    cal.max_us = static_cast<std::uint16_t>(r.max_us);
    cal.flags = r.inverted ? kCalInverted : 0;
    cal.slew_us_per_s = static_cast<std::uint16_t>(r.slew);
    if (!validCalibration(cal)) throw CLI::ValidationError("MIN_US", "must be below MAX_US");
    r.frame = makeSetCalibration(seq, static_cast<std::uint8_t>(r.channel), cal);
  } else {
    r.frame = makeSetLinkTimeout(seq, static_cast<std::uint16_t>(r.link_timeout_ms));
  }
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app("servo_config: read and set a servo board's stored settings over its serial port",
               "servo_config");
  Request r;
  addCommands(app, r);
  try {
    app.parse(argc, argv);
    makeRequest(app, r);
  } catch (const CLI::ParseError& e) {
    return e.get_exit_code() == 0 ? app.exit(e) : (app.exit(e), 2);
  }
  TermiosSerialPort port(r.port, static_cast<int>(r.baud));
  std::string error;
  if (!port.open(error)) {
    std::fprintf(stderr, "servo_config: %s\n", error.c_str());
    return 1;
  }
  // An Uno/Nano resets when its port opens; its bootloader listens for ~1.5 s.
  std::this_thread::sleep_for(std::chrono::milliseconds(2000));
  const Frame& request = r.frame;
  Frame answer;
  if (!exchange(port, request, answer)) {
    std::fprintf(stderr, "servo_config: no answer from %s (wrong port, baud rate, or firmware?)\n",
                 r.port.c_str());
    return 1;
  }
  StatusReport s;
  Reply reply;
  if (parseStatus(answer, s)) {
    std::printf("flags 0x%02X (torque %s%s%s), reset cause 0x%02X, link timeout %u ms\n", s.flags,
                s.flags & kFlagEnabled ? "on" : "off", s.flags & kFlagLinkLost ? ", link lost" : "",
                s.flags & kFlagWatchdogReset ? ", watchdog reset" : "", s.reset_cause,
                s.link_timeout_ms);
    std::printf("frames %u, bad crc %u, bad length %u, garbage bytes %u, rx overruns %u\n",
                s.frames, s.bad_crc, s.bad_length, s.garbage_bytes, s.rx_overruns);
    for (int c = 0; c < s.channels; ++c)
      std::printf("channel %d pulse %.2f us\n", c, s.pulse_qus[c] / 4.0);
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
