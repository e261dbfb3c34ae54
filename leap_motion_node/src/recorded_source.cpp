#include "recorded_source.h"

#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <csignal>
#include <cstring>
#include <map>
#include <stdexcept>
#include <thread>

#include <rosbag/bag.h>
#include <rosbag/view.h>

#include "sign_hand/HandFrame.h"
#include "sign_hand/data/frame_file.h"
#include "sign_hand/ros/frame_conversion.h"
#include "sign_hand/util/regular_file.h"

namespace sign_hand {
namespace {

// Every HandFrame on `frame_topic` with the ground truth that starts on it; `wrong_type` counts
// messages of another type on that topic. Throws what rosbag and the deserialiser throw.
void readBag(rosbag::Bag& bag, const std::string& frame_topic, const std::string& truth_topic,
             std::vector<SourceEvent>& events, std::size_t& wrong_type, std::size_t& spans) {
  // Ground truth first, keyed by the first frame of its span, so each span can ride on the
  // frame it starts with.
  std::map<std::int64_t, sign_hand::GroundTruth> truth_by_frame;
  for (const rosbag::MessageInstance& m : rosbag::View(bag, rosbag::TopicQuery(truth_topic))) {
    if (auto gt = m.instantiate<sign_hand::GroundTruth>()) truth_by_frame[gt->first_frame_id] = *gt;
  }
  for (const rosbag::MessageInstance& m : rosbag::View(bag, rosbag::TopicQuery(frame_topic))) {
    auto msg = m.instantiate<sign_hand::HandFrame>();
    if (!msg) {
      ++wrong_type;
      continue;
    }
    SourceEvent ev;
    fromMsg(*msg, ev.frame);
    auto it = truth_by_frame.find(msg->leap_frame_id);
    if (it != truth_by_frame.end()) ev.truth = it->second;
    events.push_back(std::move(ev));
  }
  spans = truth_by_frame.size();
}

// rosbag trusts the offsets and lengths in a bag's index and record headers: a bag with bytes
// overwritten there makes it read outside its buffers (SIGSEGV in Bag::readHeaderFromBuffer,
// test/nodes/test_recorded_source.cpp) - which would take leap_motion_node down with it. So the
// bag is read once in a child process first; only when that child ends normally (having
// loaded it, or with an exception that the real read below reports) is it read here. Returns
// why the child did not end normally, "" if it did.
std::string probeBag(const std::string& path, const std::string& frame_topic,
                     const std::string& truth_topic) {
  const pid_t child = ::fork();
  if (child < 0) return "";  // cannot probe: read it directly, as before
  if (child == 0) {
    const rlimit no_core{0, 0};
    ::setrlimit(RLIMIT_CORE, &no_core);  // a crash here is expected, not worth a core file
    int code = 0;
    try {
      rosbag::Bag bag;
      bag.open(path, rosbag::bagmode::Read);
      std::vector<SourceEvent> events;
      std::size_t wrong_type = 0, spans = 0;
      readBag(bag, frame_topic, truth_topic, events, wrong_type, spans);
    } catch (...) {
      code = 3;  // an exception: the read in the parent reports it
    }
    ::_exit(code);  // no atexit handlers, no ROS shutdown in the child
  }
  // A damaged index may also send rosbag round in circles: give up after a minute.
  int status = 0;
  for (int waited_ms = 0;; waited_ms += 10) {
    const pid_t done = ::waitpid(child, &status, WNOHANG);
    if (done == child) break;
    if (done < 0) return "";
    if (waited_ms > 60'000) {
      ::kill(child, SIGKILL);
      ::waitpid(child, &status, 0);
      return "reading it did not finish within 60 s";
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  if (WIFSIGNALED(status))
    return std::string("rosbag crashed reading it (") + ::strsignal(WTERMSIG(status)) +
           "): a damaged record header or index";
  return "";
}

}  // namespace

std::unique_ptr<RecordedSource> RecordedSource::fromBag(const std::string& path,
                                                        const std::string& frame_topic,
                                                        const std::string& truth_topic) {
  auto src = std::make_unique<RecordedSource>();
  // stat() first: rosbag would block on a FIFO and report a directory as an I/O error.
  if (const std::string problem = core::regularFileProblem(path); !problem.empty())
    throw std::runtime_error(path + ": cannot open bag: " + problem);
  rosbag::Bag bag;
  std::size_t wrong_type = 0;
  std::size_t spans = 0;
  try {
    bag.open(path, rosbag::bagmode::Read);
  } catch (const rosbag::BagException& e) {
    throw std::runtime_error(path + ": cannot open bag: " + e.what());
  }
  if (const std::string crash = probeBag(path, frame_topic, truth_topic); !crash.empty())
    throw std::runtime_error(path + ": corrupt bag: " + crash);
  try {
    readBag(bag, frame_topic, truth_topic, src->events_, wrong_type, spans);
  } catch (const rosbag::BagException& e) {
    // A damaged chunk or index is found only while reading (BagFormatException,
    // BagIOException, BagUnindexedException are BagExceptions); the message alone would not
    // say which bag.
    throw std::runtime_error(path + ": corrupt bag: " + e.what());
  } catch (const ros::Exception& e) {
    // A message whose bytes do not deserialise (ros::serialization::StreamOverrunException).
    throw std::runtime_error(path + ": corrupt bag: a message does not deserialise: " + e.what());
  }
  if (src->events_.empty())
    throw std::runtime_error(
        path + ": no sign_hand/HandFrame messages on topic '" + frame_topic + "'" +
        (wrong_type ? " (" + std::to_string(wrong_type) + " of another type)" : ""));
  src->description_ = "bag " + path + " (" + std::to_string(src->events_.size()) + " frames on " +
                      frame_topic + ", " + std::to_string(spans) + " ground-truth spans)";
  return src;
}

std::unique_ptr<RecordedSource> RecordedSource::fromFrameFile(const std::string& path) {
  auto src = std::make_unique<RecordedSource>();
  core::FrameFileReadResult r;
  try {
    r = core::readFrameFile(path);
  } catch (const core::FrameFileError& e) {
    throw std::runtime_error(e.what());
  }
  src->dropped_rows_ = r.rows_dropped;
  src->load_errors_ = r.errors;
  // A frame file carries a label on every row: turn runs of equal labels into spans.
  std::size_t i = 0;
  while (i < r.frames.size()) {
    std::size_t j = i;
    while (j + 1 < r.frames.size() && r.frames[j + 1].label == r.frames[i].label &&
           r.frames[j + 1].sample == r.frames[i].sample)
      ++j;
    for (std::size_t k = i; k <= j; ++k) {
      SourceEvent ev;
      ev.frame = r.frames[k].frame;
      if (k == i) {
        sign_hand::GroundTruth gt;
        gt.header.stamp = ros::Time(std::max(0.0, ev.frame.stamp));
        gt.first_frame_id = r.frames[i].frame.frame_id;
        gt.last_frame_id = r.frames[j].frame.frame_id;
        gt.label = r.frames[i].label;
        gt.kind = gt.label.empty() ? sign_hand::GroundTruth::KIND_TRANSITION
                                   : sign_hand::GroundTruth::KIND_STATIC;
        ev.truth = gt;
      }
      src->events_.push_back(std::move(ev));
    }
    i = j + 1;
  }
  if (src->events_.empty()) throw std::runtime_error(path + ": no readable frames");
  src->description_ = "frame file " + path + " (" + std::to_string(src->events_.size()) +
                      " frames, " + std::to_string(r.rows_dropped) + " rows dropped)";
  return src;
}

std::optional<SourceEvent> RecordedSource::next(double /*timeout_s*/) {
  if (cursor_ >= events_.size()) return std::nullopt;
  return events_[cursor_++];
}

}  // namespace sign_hand
