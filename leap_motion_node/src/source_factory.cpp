#include "source_factory.h"

#include <stdexcept>

#include "leapc_source.h"
#include "recorded_source.h"
#include "simulator_source.h"

namespace sign_hand {

std::unique_ptr<FrameSource> makeFrameSource(ros::NodeHandle& pnh) {
  const std::string kind = pnh.param<std::string>("source", "replay");
  if (kind == "leapc") {
    LeapcOptions opt;
    opt.preferred_hand = pnh.param<std::string>("preferred_hand", "any");
    if (opt.preferred_hand != "any" && opt.preferred_hand != "left" && opt.preferred_hand != "right")
      throw std::runtime_error("~preferred_hand must be any, left or right, not '" + opt.preferred_hand + "'");
    opt.tracking_mode = pnh.param<std::string>("tracking_mode", opt.tracking_mode);
    opt.device_serial = pnh.param<std::string>("device_serial", opt.device_serial);
    opt.backoff_min_s = pnh.param("reconnect_backoff_min", opt.backoff_min_s);
    opt.backoff_max_s = pnh.param("reconnect_backoff_max", opt.backoff_max_s);
    opt.lost_frame_period_s = pnh.param("lost_frame_period", opt.lost_frame_period_s);
    opt.clock_resync_s = pnh.param("clock_resync", opt.clock_resync_s);
    std::string error;
    auto src = makeLeapcSource(opt, &error);
    if (!src) throw std::runtime_error(error);
    return src;
  }
  if (kind == "replay") {
    const std::string bag = pnh.param<std::string>("bag", "");
    const std::string frame_file = pnh.param<std::string>("frame_file", "");
    if (bag.empty() == frame_file.empty())
      throw std::runtime_error("~source replay needs exactly one of ~bag and ~frame_file");
    if (!bag.empty())
      return RecordedSource::fromBag(bag, pnh.param<std::string>("bag_topic", "/hand_data_static"),
                                     pnh.param<std::string>("truth_topic", "/ground_truth"));
    auto src = RecordedSource::fromFrameFile(frame_file);
    for (const auto& e : src->loadErrors()) ROS_WARN("%s", e.c_str());
    return src;
  }
  if (kind == "simulator") return makeSimulatorSource(pnh);
  throw std::runtime_error("unknown ~source '" + kind + "' (leapc, replay or simulator)");
}

}  // namespace sign_hand
