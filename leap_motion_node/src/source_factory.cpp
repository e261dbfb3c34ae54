#include "source_factory.h"

#include <stdexcept>

#include "leapc_source.h"
#include "recorded_source.h"
#include "simulator_source.h"

namespace sign_hand {

std::unique_ptr<FrameSource> makeFrameSource(const LeapMotionNodeConfig& config) {
  const std::string& kind = config.source;
  if (kind == "leapc") {
    const LeapcOptions& opt = config.leapc;  // checked by the parameter table
    std::string error;
    auto src = makeLeapcSource(opt, &error);
    if (!src) throw std::runtime_error(error);
    return src;
  }
  if (kind == "replay") {
    const std::string& bag = config.bag;
    const std::string& frame_file = config.frame_file;
    if (bag.empty() == frame_file.empty())
      throw std::runtime_error("~source replay needs exactly one of ~bag and ~frame_file");
    if (!bag.empty()) return RecordedSource::fromBag(bag, config.bag_topic, config.truth_topic);
    auto src = RecordedSource::fromFrameFile(frame_file);
    for (const auto& e : src->loadErrors()) ROS_WARN_NAMED("leap", "%s", e.c_str());
    return src;
  }
  if (kind == "simulator") return makeSimulatorSource(config);
  throw std::runtime_error("unknown ~source '" + kind + "' (leapc, replay or simulator)");
}

}  // namespace sign_hand
