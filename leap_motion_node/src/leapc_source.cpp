#include "leapc_source.h"

#ifdef SIGN_HAND_HAVE_LEAPC

#include <LeapC.h>

#include <ros/console.h>

#include "leap_hand_conversion.h"

namespace sign_hand {
namespace {

const char* resultName(eLeapRS rs) {
  switch (rs) {
    case eLeapRS_Success: return "success";
    case eLeapRS_Timeout: return "timeout";
    case eLeapRS_NotConnected: return "not connected";
    case eLeapRS_HandshakeIncomplete: return "handshake incomplete";
    case eLeapRS_ConcurrencyViolation: return "concurrency violation";
    case eLeapRS_NotAvailable: return "not available";
    default: return "error";
  }
}

class LeapcSource : public FrameSource {
 public:
  explicit LeapcSource(const LeapcOptions& options) : options_(options) {}
  ~LeapcSource() override {
    if (connection_) {
      LeapCloseConnection(connection_);
      LeapDestroyConnection(connection_);
    }
  }

  bool open(std::string* error) {
    eLeapRS rs = LeapCreateConnection(nullptr, &connection_);
    if (LEAP_FAILED(rs)) {
      *error = std::string("LeapCreateConnection failed: ") + resultName(rs);
      return false;
    }
    rs = LeapOpenConnection(connection_);
    if (LEAP_FAILED(rs)) {
      *error = std::string("LeapOpenConnection failed: ") + resultName(rs);
      return false;
    }
    return true;
  }

  std::string describe() const override { return "Leap Motion device (LeapC)"; }
  bool needsPacing() const override { return false; }

  std::optional<SourceEvent> next(double timeout_s) override {
    LEAP_CONNECTION_MESSAGE msg;
    // Only this thread polls the connection (LeapC allows a single poller).
    const eLeapRS rs = LeapPollConnection(connection_, static_cast<uint32_t>(timeout_s * 1000.0), &msg);
    if (rs == eLeapRS_Timeout) return std::nullopt;
    if (LEAP_FAILED(rs)) {
      ROS_WARN_THROTTLE(5.0, "LeapPollConnection: %s (is the tracking service running?)", resultName(rs));
      return std::nullopt;
    }
    switch (msg.type) {
      case eLeapEventType_Tracking: return convert(*msg.tracking_event);
      case eLeapEventType_Connection: ROS_INFO("Leap service connected"); break;
      case eLeapEventType_ConnectionLost: ROS_WARN("Leap service connection lost"); break;
      case eLeapEventType_Device: ROS_INFO("Leap device attached"); break;
      case eLeapEventType_DeviceLost: ROS_WARN("Leap device lost (unplugged?)"); break;
      case eLeapEventType_DeviceFailure: ROS_ERROR("Leap device failure"); break;
      default: break;
    }
    return std::nullopt;
  }

 private:
  std::optional<SourceEvent> convert(const LEAP_TRACKING_EVENT& ev) {
    SourceEvent out;
    core::HandFrame& f = out.frame;
    f.frame_id = ev.tracking_frame_id;
    // LeapC timestamps are microseconds on the service's clock; the node re-stamps live frames
    // with ROS time on arrival, so only differences of this clock are used (for velocities).
    const double t = static_cast<double>(ev.info.timestamp) * 1e-6;
    f.stamp = t;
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
    convertLeapHand(*chosen, chosen->type == eLeapHandType_Left ? core::HandSide::kLeft : core::HandSide::kRight, f);
    const bool same_hand = have_previous_ && previous_hand_id_ == chosen->id;
    differentiateTips(previous_, same_hand ? t - previous_.stamp : 0.0, f);
    previous_ = f;
    previous_hand_id_ = chosen->id;
    have_previous_ = true;
    return out;
  }

  LeapcOptions options_;
  LEAP_CONNECTION connection_ = nullptr;
  core::HandFrame previous_;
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
