// Flush on silence: the frame stream has stopped (no frame for a timeout: the device unplugged,
// the service stopped, a replay ended without its end-of-recording message). The arbiter holds
// postures back while a gesture candidate might contain them, and the spotter waits for frames
// to confirm its candidate; without frames both would hold what they have until the stream
// comes back. The node asks this watch, on a timer, whether the stream has gone silent, and
// then flushes the spotter and the arbiter (what was complete goes out, the rest is dropped).
//
// The times are the receiver's own clock (seconds, monotonic), not the frames' stamps: a
// stopped stream has no stamps.
#pragma once

namespace sign_hand::core {

class StreamSilence {
 public:
  // timeout_s <= 0: never silent (flush on silence off).
  explicit StreamSilence(double timeout_s) : timeout_s_(timeout_s) {}

  // A frame arrived at now_s.
  void frameArrived(double now_s) {
    last_frame_ = now_s;
    have_frame_ = true;
    flushed_ = false;
  }
  // true once per silence: on the first call at least timeout_s after the latest frame (none
  // before the first frame, none again until frames have come back and stopped again).
  bool becameSilent(double now_s) {
    if (timeout_s_ <= 0.0 || !have_frame_ || flushed_ || now_s - last_frame_ < timeout_s_)
      return false;
    flushed_ = true;
    ++silences_;
    return true;
  }
  double timeout() const { return timeout_s_; }
  unsigned long silences() const { return silences_; }  // times the stream went silent

 private:
  double timeout_s_;
  double last_frame_ = 0.0;
  bool have_frame_ = false;
  bool flushed_ = false;
  unsigned long silences_ = 0;
};

}  // namespace sign_hand::core
