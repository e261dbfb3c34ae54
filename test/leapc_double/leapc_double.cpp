// The LeapC test double: libLeapC.so implementing the LeapC calls leapc_source.cpp makes, over
// a scripted tracking service. The script (file named by $LEAPC_DOUBLE_SCRIPT, format in
// README.md beside this file) is played step by step as LeapPollConnection is called; what the
// client did that the test cannot see on the graph (polls while failing, tracking modes asked
// for, subscriptions) goes to the file named by $LEAPC_DOUBLE_STATS, one line each.
#include <LeapC.h>

#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdarg>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <map>
#include <memory>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

// The real header packs its structs; the layouts below follow from that (sizes in bytes).
static_assert(sizeof(LEAP_VECTOR) == 12, "LEAP_VECTOR layout");
static_assert(sizeof(LEAP_BONE) == 44, "LEAP_BONE layout");
static_assert(sizeof(LEAP_DIGIT) == 184, "LEAP_DIGIT layout");
static_assert(sizeof(LEAP_PALM) == 80, "LEAP_PALM layout");
static_assert(sizeof(LEAP_HAND) == 1084, "LEAP_HAND layout");
static_assert(sizeof(LEAP_TRACKING_EVENT) == 48, "LEAP_TRACKING_EVENT layout");
static_assert(sizeof(LEAP_CONNECTION_MESSAGE) == 20, "LEAP_CONNECTION_MESSAGE layout");
static_assert(sizeof(LEAP_DEVICE_REF) == 12, "LEAP_DEVICE_REF layout");
static_assert(sizeof(LEAP_DEVICE_EVENT) == 20, "LEAP_DEVICE_EVENT layout");

namespace {

struct Step {
  std::string op;  // fail, wait, connect, connection_lost, device, device_lost, hand, nohand
  double seconds = 0.0;
  eLeapRS code = eLeapRS_Success;
  uint32_t device = 0;
  std::string serial;
  int frames = 0;
  double hz = 100.0;
  eLeapHandType side = eLeapHandType_Right;
  float x = 0, y = 0, z = 0;  // mm
  double latency_ms = 0.0;
};

int64_t nowUs() {
  // An arbitrary epoch (about 58 days ago), as LeapGetNow()'s is: unmapped stamps stand out.
  using namespace std::chrono;
  return duration_cast<microseconds>(steady_clock::now().time_since_epoch()).count() +
         5000000000000LL;
}

bool parseCode(const std::string& name, eLeapRS* code) {
  static const std::map<std::string, eLeapRS> codes = {
      {"NotConnected", eLeapRS_NotConnected},
      {"NotAvailable", eLeapRS_NotAvailable},
      {"UnexpectedClosed", eLeapRS_UnexpectedClosed},
      {"HandshakeIncomplete", eLeapRS_HandshakeIncomplete},
      {"UnknownError", eLeapRS_UnknownError}};
  auto it = codes.find(name);
  if (it == codes.end()) return false;
  *code = it->second;
  return true;
}

bool parseScript(const char* path, std::vector<Step>* steps) {
  std::ifstream in(path);
  if (!in) {
    std::fprintf(stderr, "leapc_double: cannot read script '%s'\n", path);
    return false;
  }
  std::string line;
  for (int number = 1; std::getline(in, line); ++number) {
    const auto hash = line.find('#');
    if (hash != std::string::npos) line.erase(hash);
    std::istringstream words(line);
    Step s;
    if (!(words >> s.op)) continue;
    bool ok = true;
    std::string extra, side, code;
    if (s.op == "fail") {
      ok = static_cast<bool>(words >> s.seconds >> code) && parseCode(code, &s.code);
    } else if (s.op == "wait") {
      ok = static_cast<bool>(words >> s.seconds);
    } else if (s.op == "device") {
      ok = static_cast<bool>(words >> s.device >> s.serial);
    } else if (s.op == "device_lost") {
      ok = static_cast<bool>(words >> s.device);
    } else if (s.op == "hand") {
      ok = static_cast<bool>(words >> s.device >> s.frames >> s.hz >> side >> s.x >> s.y >> s.z >>
                             s.latency_ms) &&
           (side == "left" || side == "right");
      s.side = side == "left" ? eLeapHandType_Left : eLeapHandType_Right;
    } else if (s.op == "nohand") {
      ok = static_cast<bool>(words >> s.device >> s.frames >> s.hz >> s.latency_ms);
    } else if (s.op != "connect" && s.op != "connection_lost") {
      ok = false;
    }
    if (ok && (words >> extra)) ok = false;
    if (ok && (s.op == "hand" || s.op == "nohand") && !(s.hz > 0.0 && s.frames > 0)) ok = false;
    if (!ok) {
      std::fprintf(stderr,
                   "leapc_double: %s:%d: cannot read step '%s' (see test/leapc_double/README.md)\n",
                   path, number, line.c_str());
      return false;
    }
    steps->push_back(s);
  }
  return true;
}

struct Device {
  uint32_t id = 0;
  std::string serial;
  int64_t next_frame_id = 1;  // tracking frame ids restart when a device (re)starts streaming
};

}  // namespace

struct _LEAP_DEVICE {
  uint32_t id;
};

struct _LEAP_CONNECTION {
  uint32_t flags = 0;
  bool opened = false;
  std::vector<Step> script;
  size_t step = 0;
  bool step_started = false;
  int64_t step_start_us = 0;
  int frame = 0;              // frames of the current hand/nohand step sent so far
  uint64_t failed_polls = 0;  // polls answered with the current fail step's code
  uint32_t next_hand_id = 1;
  std::map<uint32_t, std::unique_ptr<Device>> attached;
  std::map<uint32_t, bool> subscribed;
  std::atomic<bool> polling{false};
  std::FILE* stats = nullptr;

  // Storage behind the pointers in the last message (valid until the next poll, as in LeapC).
  LEAP_CONNECTION_EVENT connection_event{};
  LEAP_CONNECTION_LOST_EVENT connection_lost_event{};
  LEAP_DEVICE_EVENT device_event{};
  LEAP_TRACKING_MODE_EVENT tracking_mode_event{};
  LEAP_TRACKING_EVENT tracking_event{};
  LEAP_HAND hand{};
  bool tracking_mode_pending = false;

  void stat(const char* fmt, ...) __attribute__((format(printf, 2, 3)));
};

void _LEAP_CONNECTION::stat(const char* fmt, ...) {
  if (!stats) return;
  va_list args;
  va_start(args, fmt);
  std::vfprintf(stats, fmt, args);
  va_end(args);
  std::fputc('\n', stats);
  std::fflush(stats);
}

namespace {

// The one connection a client of this double has (LeapOpenDevice and LeapGetDeviceInfo get none).
LEAP_CONNECTION g_connection = nullptr;

LEAP_VECTOR vec(float x, float y, float z) {
  LEAP_VECTOR v;
  v.x = x;
  v.y = y;
  v.z = z;
  return v;
}

// A flat hand, fingers straight ahead (-z, away from the user), palm down (-y), moving +1 mm in
// x per frame. Finger i's carpal end sits at palm + (-30 + 15 i, 0, -40) mm; bones are 20 mm
// long along -z; the thumb's metacarpal has zero length, as in LeapC.
void fillHand(const Step& s, int k, uint32_t id, LEAP_HAND* hand) {
  std::memset(hand, 0, sizeof(*hand));
  hand->id = id;
  hand->type = s.side;
  hand->confidence = 1.0f;
  hand->visible_time = static_cast<uint64_t>(k * 1e6 / s.hz);
  const float px = s.x + static_cast<float>(k);
  hand->palm.position = vec(px, s.y, s.z);
  hand->palm.stabilized_position = hand->palm.position;
  hand->palm.velocity = vec(static_cast<float>(s.hz), 0.0f, 0.0f);  // 1 mm a frame
  hand->palm.normal = vec(0.0f, -1.0f, 0.0f);
  hand->palm.direction = vec(0.0f, 0.0f, -1.0f);
  hand->palm.width = 80.0f;
  hand->palm.orientation.w = 1.0f;
  for (int i = 0; i < 5; ++i) {
    LEAP_DIGIT& d = hand->digits[i];
    d.finger_id = static_cast<int32_t>(id * 10 + i);
    d.is_extended = 1;
    const float bx = px - 30.0f + 15.0f * i, by = s.y, bz = s.z - 40.0f;
    float z = bz;
    for (int b = 0; b < 4; ++b) {
      LEAP_BONE& bone = d.bones[b];
      bone.prev_joint = vec(bx, by, z);
      if (!(i == 0 && b == 0)) z -= 20.0f;
      bone.next_joint = vec(bx, by, z);
      bone.width = 15.0f;
      bone.rotation.w = 1.0f;
    }
  }
}

// Sleeps until `due_us` or `timeout_ms` from now, whichever is first; true if due_us came.
bool waitUntil(int64_t due_us, uint32_t timeout_ms) {
  const int64_t now = nowUs();
  if (now >= due_us) return true;
  const int64_t wait = std::min<int64_t>(due_us - now, static_cast<int64_t>(timeout_ms) * 1000);
  std::this_thread::sleep_for(std::chrono::microseconds(wait));
  return nowUs() >= due_us;
}

eLeapRS poll(LEAP_CONNECTION c, uint32_t timeout_ms, LEAP_CONNECTION_MESSAGE* msg) {
  if (c->tracking_mode_pending) {  // the answer to LeapSetTrackingMode(Ex)
    c->tracking_mode_pending = false;
    msg->type = eLeapEventType_TrackingMode;
    msg->tracking_mode_event = &c->tracking_mode_event;
    return eLeapRS_Success;
  }
  while (c->step < c->script.size()) {
    const Step& s = c->script[c->step];
    if (!c->step_started) {
      c->step_started = true;
      c->step_start_us = nowUs();
      c->frame = 0;
      c->failed_polls = 0;
    }
    auto advance = [c] {
      ++c->step;
      c->step_started = false;
    };
    const double elapsed = (nowUs() - c->step_start_us) * 1e-6;
    if (s.op == "fail") {
      if (elapsed < s.seconds) {
        ++c->failed_polls;
        return s.code;  // at once, as LeapC does without a service
      }
      c->stat("fail_polls %.3f %llu %.1f", s.seconds,
              static_cast<unsigned long long>(c->failed_polls), c->failed_polls / s.seconds);
      advance();
    } else if (s.op == "wait") {
      if (!waitUntil(c->step_start_us + static_cast<int64_t>(s.seconds * 1e6), timeout_ms))
        return eLeapRS_Timeout;
      advance();
    } else if (s.op == "connect") {
      advance();
      msg->type = eLeapEventType_Connection;
      msg->connection_event = &c->connection_event;
      return eLeapRS_Success;
    } else if (s.op == "connection_lost") {
      advance();
      c->attached.clear();
      c->subscribed.clear();
      msg->type = eLeapEventType_ConnectionLost;
      msg->connection_lost_event = &c->connection_lost_event;
      return eLeapRS_Success;
    } else if (s.op == "device" || s.op == "device_lost") {
      advance();
      const bool attach = s.op == "device";
      if (attach) {
        auto d = std::make_unique<Device>();
        d->id = s.device;
        d->serial = s.serial;
        c->attached[s.device] = std::move(d);
      }
      auto it = c->attached.find(s.device);
      c->device_event = LEAP_DEVICE_EVENT{};
      c->device_event.device.handle = it == c->attached.end() ? nullptr : it->second.get();
      c->device_event.device.id = s.device;
      c->device_event.status = attach ? static_cast<uint32_t>(eLeapDeviceStatus_Streaming) : 0u;
      if (!attach) {
        c->attached.erase(s.device);
        c->subscribed.erase(s.device);
      }
      msg->type = attach ? eLeapEventType_Device : eLeapEventType_DeviceLost;
      msg->device_event = &c->device_event;
      return eLeapRS_Success;
    } else {  // hand / nohand: frames at s.hz, stamped latency_ms before they are handed out
      if (c->frame >= s.frames) {
        ++c->next_hand_id;
        advance();
        continue;
      }
      const int64_t due = c->step_start_us + static_cast<int64_t>(c->frame * 1e6 / s.hz);
      if (!waitUntil(due, timeout_ms)) return eLeapRS_Timeout;
      const int k = c->frame++;
      auto dev = c->attached.find(s.device);
      if (dev == c->attached.end()) continue;  // unplugged: no frames
      const bool multi = (c->flags & eLeapConnectionConfig_MultiDeviceAware) != 0;
      if (multi && !c->subscribed[s.device]) continue;  // not for this client
      LEAP_TRACKING_EVENT& ev = c->tracking_event;
      ev = LEAP_TRACKING_EVENT{};
      ev.tracking_frame_id = dev->second->next_frame_id++;
      ev.info.frame_id = ev.tracking_frame_id;
      ev.info.timestamp = due - static_cast<int64_t>(s.latency_ms * 1000.0);
      ev.framerate = static_cast<float>(s.hz);
      if (s.op == "hand") {
        fillHand(s, k, c->next_hand_id, &c->hand);
        ev.nHands = 1;
        ev.pHands = &c->hand;
      }
      msg->type = eLeapEventType_Tracking;
      msg->tracking_event = &ev;
      msg->device_id = s.device;
      return eLeapRS_Success;
    }
  }
  std::this_thread::sleep_for(
      std::chrono::milliseconds(timeout_ms));  // script played: an idle service
  return eLeapRS_Timeout;
}

}  // namespace

extern "C" {

LEAP_EXPORT int64_t LEAP_CALL LeapGetNow(void) { return nowUs(); }

LEAP_EXPORT eLeapRS LEAP_CALL LeapCreateConnection(const LEAP_CONNECTION_CONFIG* pConfig,
                                                   LEAP_CONNECTION* phConnection) {
  if (!phConnection) return eLeapRS_InvalidArgument;
  auto c = std::make_unique<_LEAP_CONNECTION>();
  if (pConfig) c->flags = pConfig->flags;
  const char* script = std::getenv("LEAPC_DOUBLE_SCRIPT");
  if (!script || !parseScript(script, &c->script)) {
    if (!script) std::fprintf(stderr, "leapc_double: set LEAPC_DOUBLE_SCRIPT to a script file\n");
    return eLeapRS_InvalidArgument;
  }
  if (const char* stats = std::getenv("LEAPC_DOUBLE_STATS")) c->stats = std::fopen(stats, "w");
  c->stat("connection_flags %u", c->flags);
  g_connection = c.release();
  *phConnection = g_connection;
  return eLeapRS_Success;
}

LEAP_EXPORT eLeapRS LEAP_CALL LeapOpenConnection(LEAP_CONNECTION hConnection) {
  if (!hConnection) return eLeapRS_InvalidArgument;
  hConnection->opened = true;
  return eLeapRS_Success;
}

LEAP_EXPORT eLeapRS LEAP_CALL LeapPollConnection(LEAP_CONNECTION hConnection, uint32_t timeout,
                                                 LEAP_CONNECTION_MESSAGE* evt) {
  if (!hConnection || !evt) return eLeapRS_InvalidArgument;
  if (!hConnection->opened) return eLeapRS_NotConnected;
  if (hConnection->polling.exchange(true)) return eLeapRS_ConcurrentPoll;
  *evt = LEAP_CONNECTION_MESSAGE{};
  evt->size = sizeof(*evt);
  const eLeapRS rs = poll(hConnection, timeout, evt);
  hConnection->polling = false;
  return rs;
}

LEAP_EXPORT eLeapRS LEAP_CALL LeapSetTrackingMode(LEAP_CONNECTION hConnection,
                                                  eLeapTrackingMode mode) {
  if (!hConnection) return eLeapRS_InvalidArgument;
  hConnection->stat("set_tracking_mode 0 %d", static_cast<int>(mode));
  hConnection->tracking_mode_event.current_tracking_mode = mode;
  hConnection->tracking_mode_pending = true;
  return eLeapRS_Success;
}

LEAP_EXPORT eLeapRS LEAP_CALL LeapSetTrackingModeEx(LEAP_CONNECTION hConnection,
                                                    LEAP_DEVICE hDevice, eLeapTrackingMode mode) {
  if (!hConnection || !hDevice) return eLeapRS_InvalidArgument;
  hConnection->stat("set_tracking_mode %u %d", hDevice->id, static_cast<int>(mode));
  hConnection->tracking_mode_event.current_tracking_mode = mode;
  hConnection->tracking_mode_pending = true;
  return eLeapRS_Success;
}

LEAP_EXPORT eLeapRS LEAP_CALL LeapGetDeviceList(LEAP_CONNECTION hConnection,
                                                LEAP_DEVICE_REF* pArray, uint32_t* pnArray) {
  if (!hConnection || !pnArray) return eLeapRS_InvalidArgument;
  const uint32_t n = static_cast<uint32_t>(hConnection->attached.size());
  if (!pArray) {
    *pnArray = n;
    return eLeapRS_Success;
  }
  if (*pnArray < n) {
    *pnArray = n;
    return eLeapRS_InsufficientBuffer;
  }
  uint32_t i = 0;
  for (auto& entry : hConnection->attached) {
    pArray[i].handle = entry.second.get();
    pArray[i].id = entry.first;
    ++i;
  }
  *pnArray = n;
  return eLeapRS_Success;
}

// Device handles stay valid after the device is unplugged (LeapCloseDevice still frees them);
// they carry the id, and LeapGetDeviceInfo looks the device up by it.
LEAP_EXPORT eLeapRS LEAP_CALL LeapOpenDevice(LEAP_DEVICE_REF rDevice, LEAP_DEVICE* phDevice) {
  if (!phDevice || !g_connection) return eLeapRS_InvalidArgument;
  if (!g_connection->attached.count(rDevice.id)) return eLeapRS_CannotOpenDevice;
  *phDevice = new _LEAP_DEVICE{rDevice.id};
  return eLeapRS_Success;
}

LEAP_EXPORT eLeapRS LEAP_CALL LeapSubscribeEvents(LEAP_CONNECTION hConnection,
                                                  LEAP_DEVICE hDevice) {
  if (!hConnection || !hDevice) return eLeapRS_InvalidArgument;
  hConnection->subscribed[hDevice->id] = true;
  hConnection->stat("subscribe %u", hDevice->id);
  return eLeapRS_Success;
}

LEAP_EXPORT eLeapRS LEAP_CALL LeapGetDeviceInfo(LEAP_DEVICE hDevice, LEAP_DEVICE_INFO* info) {
  if (!hDevice || !info || !g_connection) return eLeapRS_InvalidArgument;
  auto it = g_connection->attached.find(hDevice->id);
  if (it == g_connection->attached.end()) return eLeapRS_CannotOpenDevice;
  const std::string& serial = it->second->serial;
  info->status = eLeapDeviceStatus_Streaming;
  info->caps = 0;
  info->pid = eLeapDevicePID_LMC2;
  info->baseline = 40000;
  info->h_fov = info->v_fov = 2.44f;
  info->range = 800000;
  const uint32_t needed = static_cast<uint32_t>(serial.size() + 1);
  if (!info->serial || info->serial_length < needed) {
    info->serial_length = needed;
    return eLeapRS_InsufficientBuffer;
  }
  std::memcpy(info->serial, serial.c_str(), needed);
  info->serial_length = needed;
  return eLeapRS_Success;
}

LEAP_EXPORT void LEAP_CALL LeapCloseDevice(LEAP_DEVICE hDevice) { delete hDevice; }

LEAP_EXPORT void LEAP_CALL LeapCloseConnection(LEAP_CONNECTION hConnection) {
  if (hConnection) hConnection->opened = false;
}

LEAP_EXPORT void LEAP_CALL LeapDestroyConnection(LEAP_CONNECTION hConnection) {
  if (!hConnection) return;
  if (hConnection == g_connection) g_connection = nullptr;
  if (hConnection->stats) std::fclose(hConnection->stats);
  delete hConnection;
}

}  // extern "C"
