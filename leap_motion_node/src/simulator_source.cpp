#include "simulator_source.h"

#include <sstream>
#include <stdexcept>

#include <ros/package.h>

#include "sign_hand/sim/hand_model.h"
#include "sign_hand/sim/robot_performer.h"
#include "sign_hand/sim/session_simulator.h"

namespace sign_hand {
namespace {

class SimulatorSource : public FrameSource {
 public:
  SimulatorSource(sim::HandModel model, const sim::SessionConfig& config)
      : model_(std::move(model)), sim_(model_, config) {
    description_ =
        std::string("hand simulator (") + sim::modeName(config.mode) + ", subject " +
        sim_.subject().id + ", seed " + std::to_string(config.seed) + ", " +
        (config.sequence.empty() ? "random postures"
                                 : std::to_string(config.sequence.size()) + " postures") +
        ")";
  }

  std::string describe() const override { return description_; }
  bool needsPacing() const override { return true; }
  bool finished() const override { return sim_.finished(); }

  std::optional<SourceEvent> next(double) override {
    if (sim_.finished()) return std::nullopt;
    SourceEvent ev;
    ev.frame = sim_.next();
    if (sim_.spanStarted()) {
      const sim::GroundTruthSpan& s = sim_.span();
      sign_hand::GroundTruth gt;
      gt.header.stamp = ros::Time(std::max(0.0, s.first_stamp_s));
      gt.first_frame_id = s.first_frame_id;
      gt.last_frame_id = s.last_frame_id;
      gt.label = s.label;
      gt.kind = static_cast<std::uint8_t>(s.kind);
      ev.truth = gt;
    }
    return ev;
  }

 private:
  sim::HandModel model_;  // declared before sim_, which keeps a reference to it
  sim::SessionSimulator sim_;
  std::string description_;
};

}  // namespace

std::unique_ptr<FrameSource> makeSimulatorSource(const LeapMotionNodeConfig& params) {
  sim::SessionConfig config;
  config.mode = sim::parseMode(params.sim_mode);
  config.seed = static_cast<std::uint64_t>(params.sim_seed);
  config.subject_index = params.sim_subject;
  std::istringstream labels(params.sim_sequence);
  for (std::string l; labels >> l;) config.sequence.push_back(l);
  std::string urdf = params.sim_urdf;
  if (urdf.empty()) urdf = ros::package::getPath("sign_hand") + "/urdf/human_hand.urdf";
  try {
    if (config.mode == sim::Mode::kRri) {
      // Robot A: its URDF and the pose table whose commands it performs (the closed loop
      // compares robot B's commands with these).
      std::string robot_urdf = params.sim_robot_urdf;
      std::string poses = params.sim_poses;
      if (robot_urdf.empty())
        robot_urdf = ros::package::getPath("sign_hand") + "/urdf/robot_hand.urdf";
      if (poses.empty()) poses = ros::package::getPath("sign_hand") + "/config/poses.yaml";
      config.robot = sim::RobotPerformer::load(robot_urdf, poses);
    }
    return std::make_unique<SimulatorSource>(sim::HandModel::load(urdf), config);
  } catch (const std::exception& e) {
    throw std::runtime_error(std::string("~source simulator: ") + e.what());
  }
}

}  // namespace sign_hand
