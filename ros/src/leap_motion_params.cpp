#include "sign_hand/ros/leap_motion_params.h"

namespace sign_hand {

core::ParamTable LeapMotionNodeConfig::params() {
  using namespace core;
  ParamTable t;
  t.add("source", &source, "leapc (the device), replay (a recording) or simulator",
        oneOf({"leapc", "replay", "simulator"}))
      .add("bag", &bag, "replay: rosbag with sign_hand/HandFrame messages")
      .add("frame_file", &frame_file, "replay: or a frame file (exactly one of the two)")
      .add("bag_topic", &bag_topic, "replay: the frames' topic in the bag")
      .add("truth_topic", &truth_topic, "replay: the sign_hand/GroundTruth topic in the bag")
      .add("rate", &rate, "replay: 1 real time, 2 twice as fast, 0 as fast as possible",
           nonNegative())
      .add("loop", &loop, "replay: start again at the end")
      .add("preferred_hand", &leapc.preferred_hand, "leapc: which hand to carry",
           oneOf({"any", "left", "right"}))
      .add("tracking_mode", &leapc.tracking_mode,
           "leapc: desktop, head_mounted or screentop; \"\": the service's",
           oneOf({"desktop", "head_mounted", "screentop", ""}))
      .add("device_serial", &leapc.device_serial, "leapc: the device; \"\": the default one")
      .add("reconnect_backoff_min", &leapc.backoff_min_s, "leapc: s after a failed poll",
           positive())
      .add("reconnect_backoff_max", &leapc.backoff_max_s, "leapc: s, the longest wait", positive())
      .add("lost_frame_period", &leapc.lost_frame_period_s,
           "leapc: s between invalid frames while no device streams", positive())
      .add("clock_resync", &leapc.clock_resync_s, "leapc: s between clock re-measurements",
           positive())
      .add("sim_mode", &sim_mode, "simulator: hri (a person) or rri (robot A)",
           oneOf({"hri", "rri"}))
      .add("sim_seed", &sim_seed, "simulator: every random choice follows from it")
      .add("sim_subject", &sim_subject, "simulator: subject index", nonNegative())
      .add("sim_sequence", &sim_sequence, "simulator: labels in order; \"\": random, forever")
      .add("sim_urdf", &sim_urdf, "simulator: the human hand; \"\": urdf/human_hand.urdf")
      .add("sim_robot_urdf", &sim_robot_urdf, "simulator rri: robot A; \"\": urdf/robot_hand.urdf")
      .add("sim_poses", &sim_poses, "simulator rri: robot A's poses; \"\": config/poses.yaml")
      .add("frame_id", &frame_id, "header.frame_id: the Leap device frame")
      .add("publish_dynamic", &publish_dynamic, "also publish every frame on /hand_data_dynamic")
      .add("queue_size", &queue_size, "publisher queue (frames)", atLeast(1))
      .add("wait_for_subscribers", &wait_for_subscribers,
           "recordings: wait for this many subscribers to /hand_data_static", nonNegative())
      .add("wait_timeout", &wait_timeout, "s, then start anyway", nonNegative())
      .add("start_delay", &start_delay, "s to wait after that", nonNegative())
      .add("diagnostic_period", &diagnostic_period, "s between /diagnostics updates", positive())
      .add("max_invalid_fraction", &max_invalid_fraction,
           "/diagnostics: WARN when more of a period's frames are invalid", nonNegative());
  return t;
}

}  // namespace sign_hand
