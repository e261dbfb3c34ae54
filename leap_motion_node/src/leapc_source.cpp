#include "leapc_source.h"

#ifdef SIGN_HAND_HAVE_LEAPC

#include <LeapC.h>

#include <algorithm>
#include <vector>

#include <ros/console.h>
#include <ros/time.h>

#include "leap_hand_conversion.h"

namespace sign_hand {
namespace {

const char* resultName(eLeapRS rs) {
  switch (rs) {
    case eLeapRS_Success:
      return "success";
    case eLeapRS_Timeout:
      return "timeout";
    case eLeapRS_NotConnected:
      return "not connected";
    case eLeapRS_HandshakeIncomplete:
      return "handshake incomplete";
    case eLeapRS_UnexpectedClosed:
      return "connection closed unexpectedly";
    case eLeapRS_ConcurrentPoll:
      return "concurrent poll (a second thread polled)";
    case eLeapRS_NotAvailable:
      return "tracking service not available";
    case eLeapRS_CannotOpenDevice:
      return "cannot open device";
    case eLeapRS_Unsupported:
      return "not supported by this service version";
    case eLeapRS_InvalidArgument:
      return "invalid argument";
    default:
      return "error";
  }
}

bool parseTrackingMode(const std::string& name, eLeapTrackingMode* mode) {
  if (name == "desktop")
    *mode = eLeapTrackingMode_Desktop;
  else if (name == "head_mounted")
    *mode = eLeapTrackingMode_HMD;
  else if (name == "screentop")
    *mode = eLeapTrackingMode_ScreenTop;
  else
    return false;
  return true;
}

const char* trackingModeName(eLeapTrackingMode mode) {
  switch (mode) {
    case eLeapTrackingMode_Desktop:
      return "desktop";
    case eLeapTrackingMode_HMD:
      return "head_mounted";
    case eLeapTrackingMode_ScreenTop:
      return "screentop";
    default:
      return "unknown";
  }
}

// What the node says on ~status: the service is unreachable, it has no (chosen) device, or a
// device is attached and tracking frames flow.
enum class State { kNoService, kNoDevice, kTracking };

const char* stateName(State s) {
  switch (s) {
    case State::kNoService:
      return "no_service";
    case State::kNoDevice:
      return "no_device";
    case State::kTracking:
      return "tracking";
  }
  return "";
}

double wallNow() { return ros::WallTime::now().toSec(); }

class LeapcSource : public FrameSource {
 public:
  explicit LeapcSource(const LeapcOptions& options) : options_(options) {}
  ~LeapcSource() override {
    closeDevice();
    if (connection_) {
      LeapCloseConnection(connection_);
      LeapDestroyConnection(connection_);
    }
  }

  bool open(std::string* error) {
    if (!options_.tracking_mode.empty() && !parseTrackingMode(options_.tracking_mode, &mode_)) {
      *error = "~tracking_mode must be desktop, head_mounted, screentop or \"\", not '" +
               options_.tracking_mode + "'";
      return false;
    }
    if (!(options_.backoff_min_s > 0.0) || !(options_.backoff_max_s >= options_.backoff_min_s) ||
        !(options_.lost_frame_period_s > 0.0) || !(options_.clock_resync_s > 0.0)) {
      *error =
          "~reconnect_backoff_min/max, ~lost_frame_period and ~clock_resync must be > 0 (max >= "
          "min)";
      return false;
    }
    // Choosing a device by serial needs a multi-device-aware connection: the service then
    // sends a device's events only to clients subscribed to it (LeapSubscribeEvents).
    LEAP_CONNECTION_CONFIG config{};
    config.size = sizeof(config);
    config.flags = eLeapConnectionConfig_MultiDeviceAware;
    eLeapRS rs = LeapCreateConnection(multiDevice() ? &config : nullptr, &connection_);
    if (LEAP_FAILED(rs)) {
      connection_ = nullptr;
      *error = std::string("LeapCreateConnection failed: ") + resultName(rs);
      return false;
    }
    rs = LeapOpenConnection(connection_);  // does not block; the first poll connects
    if (LEAP_FAILED(rs)) {
      *error = std::string("LeapOpenConnection failed: ") + resultName(rs);
      return false;
    }
    measureClockOffset();
    return true;
  }

  std::string describe() const override {
    return "Leap Motion device (LeapC" +
           (multiDevice() ? ", serial " + options_.device_serial
                          : std::string(", default device")) +
           ")";
  }
  bool needsPacing() const override { return false; }
  std::string status() const override { return stateName(state_); }

  std::optional<SourceEvent> next(double timeout_s) override {
    const double now = wallNow();
    if (now < retry_at_) {
      // Backing off: a failing LeapPollConnection (no service) returns at once, so polling
      // again straight away would spin a core.
      ros::WallDuration(std::min(retry_at_ - now, std::max(timeout_s, 0.0))).sleep();
      return lostFrameIfDue();
    }
    LEAP_CONNECTION_MESSAGE msg{};
    // Only this thread polls the connection (LeapC allows a single poller).
    const eLeapRS rs = LeapPollConnection(
        connection_, static_cast<uint32_t>(std::max(timeout_s, 0.0) * 1000.0), &msg);
    if (rs == eLeapRS_Timeout) return lostFrameIfDue();
    if (LEAP_FAILED(rs)) {
      onPollFailure(rs);
      return lostFrameIfDue();
    }
    backoff_s_ = 0.0;
    switch (msg.type) {
      case eLeapEventType_Tracking:
        if (multiDevice() && (!device_ || msg.device_id != device_id_))
          break;  // not the chosen device
        if (state_ != State::kTracking) setState(State::kTracking, "tracking frames arrive");
        return convert(*msg.tracking_event);
      case eLeapEventType_Connection:
        onConnection();
        break;
      case eLeapEventType_ConnectionLost:
        closeDevice();
        setState(State::kNoService, "connection to the tracking service lost");
        break;
      case eLeapEventType_Device:
        onDevice(msg.device_event->device);
        break;
      case eLeapEventType_DeviceLost:
        onDeviceLost(msg.device_event->device);
        break;
      case eLeapEventType_DeviceFailure:
        ROS_ERROR_NAMED("leap", "leap_motion: Leap device failure");
        break;  // not sent by 5.x
      case eLeapEventType_TrackingMode:
        onTrackingMode(msg.tracking_mode_event->current_tracking_mode);
        break;
      default:
        break;
    }
    return lostFrameIfDue();
  }

 private:
  bool multiDevice() const { return !options_.device_serial.empty(); }

  void onPollFailure(eLeapRS rs) {
    backoff_s_ = backoff_s_ <= 0.0 ? options_.backoff_min_s
                                   : std::min(2.0 * backoff_s_, options_.backoff_max_s);
    retry_at_ = wallNow() + backoff_s_;
    closeDevice();
    setState(State::kNoService, std::string("LeapPollConnection: ") + resultName(rs));
    ROS_WARN_THROTTLE_NAMED(
        5.0, "leap",
        "leap_motion: LeapPollConnection: %s (is the tracking service running?); "
        "next try in %.2f s",
        resultName(rs), backoff_s_);
  }

  void onConnection() {
    measureClockOffset();
    setState(State::kNoDevice, "connected to the tracking service");
    // A multi-device-aware client picks its device itself; the service announces attached
    // devices with device events (which also reach us when the chosen one is plugged in later).
    if (multiDevice()) selectDevice();
  }

  void onDevice(const LEAP_DEVICE_REF& ref) {
    if (multiDevice()) {
      if (!device_) selectDevice();
      return;
    }
    device_id_ = ref.id;
    std::string serial = "?";
    LEAP_DEVICE handle = nullptr;
    if (LEAP_SUCCEEDED(LeapOpenDevice(ref, &handle))) {
      serial = readSerial(handle);
      LeapCloseDevice(handle);
    }
    applyTrackingMode(nullptr);
    setState(State::kTracking, "device " + serial + " attached");
  }

  // Opens every attached device, keeps the one whose serial is ~device_serial and subscribes to
  // its events; closes the others.
  void selectDevice() {
    uint32_t n = 0;
    eLeapRS rs = LeapGetDeviceList(connection_, nullptr, &n);
    std::vector<LEAP_DEVICE_REF> refs(n);
    if (LEAP_SUCCEEDED(rs) && n > 0) rs = LeapGetDeviceList(connection_, refs.data(), &n);
    if (LEAP_FAILED(rs)) {
      ROS_WARN_NAMED("leap", "leap_motion: LeapGetDeviceList: %s", resultName(rs));
      return;
    }
    refs.resize(n);
    std::string seen;
    for (const LEAP_DEVICE_REF& ref : refs) {
      LEAP_DEVICE handle = nullptr;
      if (LEAP_FAILED(LeapOpenDevice(ref, &handle))) continue;
      const std::string serial = readSerial(handle);
      if (serial != options_.device_serial) {
        seen += (seen.empty() ? "" : ", ") + serial;
        LeapCloseDevice(handle);
        continue;
      }
      rs = LeapSubscribeEvents(connection_, handle);
      if (LEAP_FAILED(rs)) {
        ROS_ERROR_NAMED("leap", "leap_motion: LeapSubscribeEvents(%s): %s", serial.c_str(),
                        resultName(rs));
        LeapCloseDevice(handle);
        return;
      }
      device_ = handle;
      device_id_ = ref.id;
      applyTrackingMode(device_);
      setState(State::kTracking, "device " + serial + " attached");
      return;
    }
    ROS_WARN_NAMED("leap", "leap_motion: no attached device has serial '%s' (attached: %s)",
                   options_.device_serial.c_str(), seen.empty() ? "none" : seen.c_str());
  }

  void onDeviceLost(const LEAP_DEVICE_REF& ref) {
    if (multiDevice() && (!device_ || ref.id != device_id_)) return;  // another device
    closeDevice();
    setState(State::kNoDevice, "device lost (unplugged?)");
  }

  // Tracking modes arrived with SDK 5.0; the request is asynchronous and answered by a
  // tracking-mode event.
  void applyTrackingMode(LEAP_DEVICE device) {
    if (options_.tracking_mode.empty()) return;
    const eLeapRS rs = device ? LeapSetTrackingModeEx(connection_, device, mode_)
                              : LeapSetTrackingMode(connection_, mode_);
    if (LEAP_FAILED(rs))
      ROS_WARN_NAMED("leap", "leap_motion: setting tracking mode %s: %s", trackingModeName(mode_),
                     resultName(rs));
  }

  void onTrackingMode(eLeapTrackingMode current) {
    if (!options_.tracking_mode.empty() && current != mode_)
      ROS_WARN_NAMED("leap",
                     "leap_motion: the service reports tracking mode %s, not the requested %s",
                     trackingModeName(current), trackingModeName(mode_));
    else
      ROS_INFO_NAMED("leap", "leap_motion: tracking mode %s", trackingModeName(current));
  }

  static std::string readSerial(LEAP_DEVICE handle) {
    LEAP_DEVICE_INFO info{};
    info.size = sizeof(info);
    info.serial = nullptr;  // first call: LeapC says how long the serial is
    const eLeapRS first = LeapGetDeviceInfo(handle, &info);
    if (LEAP_FAILED(first) && first != eLeapRS_InsufficientBuffer) return "?";
    if (info.serial_length == 0) return "";
    std::vector<char> serial(info.serial_length, '\0');
    info.serial = serial.data();
    if (LEAP_FAILED(LeapGetDeviceInfo(handle, &info))) return "?";
    serial.back() = '\0';
    return serial.data();
  }

  void closeDevice() {
    if (device_) LeapCloseDevice(device_);
    device_ = nullptr;
  }

  void setState(State s, const std::string& why) {
    if (s == state_) return;
    if (state_ == State::kTracking) {
      ++losses_;
      ROS_WARN_NAMED("leap", "leap_motion: %s: now %s (loss %lu); publishing invalid frames",
                     why.c_str(), stateName(s), static_cast<unsigned long>(losses_));
    } else {
      ROS_INFO_NAMED("leap", "leap_motion: %s: now %s", why.c_str(), stateName(s));
    }
    state_ = s;
    have_previous_ = false;
    next_lost_frame_ = 0.0;  // the first invalid frame goes out at once
  }

  // While no device streams, an invalid frame every ~lost_frame_period: the classifier and the
  // recorder already treat invalid frames as "no hand", so a lost device ends a posture or a
  // gesture exactly as a hand leaving the view does.
  std::optional<SourceEvent> lostFrameIfDue() {
    if (state_ == State::kTracking) return std::nullopt;
    const double now = wallNow();
    if (now < next_lost_frame_) return std::nullopt;
    next_lost_frame_ = now + options_.lost_frame_period_s;
    SourceEvent out;
    out.frame.valid = false;
    out.frame.hands_in_view = 0;
    out.frame.frame_id = last_frame_id_;
    out.frame.stamp = ros::Time::now().toSec();
    return out;
  }

  // LeapC stamps frames in microseconds of LeapGetNow()'s clock. One LeapGetNow() bracketed by
  // two ROS clock readings gives the offset to within half the bracket (microseconds).
  void measureClockOffset() {
    const double before = ros::Time::now().toSec();
    const int64_t leap_now = LeapGetNow();
    const double after = ros::Time::now().toSec();
    clock_offset_s_ = 0.5 * (before + after) - static_cast<double>(leap_now) * 1e-6;
    clock_synced_at_ = wallNow();
  }

  std::optional<SourceEvent> convert(const LEAP_TRACKING_EVENT& ev) {
    if (wallNow() - clock_synced_at_ > options_.clock_resync_s) measureClockOffset();
    SourceEvent out;
    core::HandFrame& f = out.frame;
    if (ev.tracking_frame_id <= last_frame_id_) {
      ROS_INFO_NAMED("leap", "leap_motion: tracking frame ids restarted (%ld after %ld)",
                     static_cast<long>(ev.tracking_frame_id), static_cast<long>(last_frame_id_));
      have_previous_ = false;
    }
    f.frame_id = ev.tracking_frame_id;
    last_frame_id_ = ev.tracking_frame_id;
    // The stamp is the tracking time: the frame's LeapC timestamp mapped to ROS time, so the
    // measured latency includes the tracking service's own delay.
    const double leap_t = static_cast<double>(ev.info.timestamp) * 1e-6;
    f.stamp = leap_t + clock_offset_s_;
    f.hands_in_view = static_cast<int>(ev.nHands);
    const LEAP_HAND* chosen = nullptr;
    for (uint32_t h = 0; h < ev.nHands; ++h) {
      const LEAP_HAND& hand = ev.pHands[h];
      const bool left = hand.type == eLeapHandType_Left;
      if (options_.preferred_hand == "any" || (options_.preferred_hand == "left") == left) {
        chosen = &hand;
        break;
      }
    }
    if (!chosen) {
      f.valid = false;  // no (preferred) hand: an invalid frame, as the thesis counts them
      have_previous_ = false;
      return out;
    }
    // Gemini reports confidence 1.0 always (LEAP_HAND::confidence is "not currently used").
    convertLeapHand(
        *chosen,
        chosen->type == eLeapHandType_Left ? core::HandSide::kLeft : core::HandSide::kRight, f);
    const bool same_hand = have_previous_ && previous_hand_id_ == chosen->id;
    differentiateTips(previous_, same_hand ? leap_t - previous_leap_t_ : 0.0, f);
    previous_ = f;
    previous_leap_t_ = leap_t;
    previous_hand_id_ = chosen->id;
    have_previous_ = true;
    return out;
  }

  LeapcOptions options_;
  eLeapTrackingMode mode_ = eLeapTrackingMode_Desktop;
  LEAP_CONNECTION connection_ = nullptr;
  LEAP_DEVICE device_ = nullptr;  // the chosen device (multi-device mode only)
  uint32_t device_id_ = 0;

  State state_ = State::kNoService;
  std::uint64_t losses_ = 0;
  double backoff_s_ = 0.0;
  double retry_at_ = 0.0;
  double next_lost_frame_ = 0.0;

  double clock_offset_s_ = 0.0;  // ROS time - LeapC time, s
  double clock_synced_at_ = 0.0;

  std::int64_t last_frame_id_ = 0;
  core::HandFrame previous_;
  double previous_leap_t_ = 0.0;
  uint32_t previous_hand_id_ = 0;
  bool have_previous_ = false;
};

}  // namespace

std::unique_ptr<FrameSource> makeLeapcSource(const LeapcOptions& options, std::string* error) {
  auto src = std::make_unique<LeapcSource>(options);
  if (!src->open(error)) return nullptr;
  return src;
}

}  // namespace sign_hand

#else  // no LeapC in this build

namespace sign_hand {

std::unique_ptr<FrameSource> makeLeapcSource(const LeapcOptions&, std::string* error) {
  *error =
      "this build has no LeapC support: install the Ultraleap SDK and rebuild (README, "
      "'Leap SDK on the lab PC'), or use ~source:=replay / simulator";
  return nullptr;
}

}  // namespace sign_hand

#endif
