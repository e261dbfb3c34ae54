// hand_markers: the tracked hand as rviz markers (visualization_msgs/MarkerArray on
// hand_markers), in the frame the HandFrames are stamped in (leap_hands; TF places it, see
// leap_frame_publisher). Four markers per valid frame, namespace "hand":
//   id 0 palm     SPHERE at palm_position
//   id 1 joints   SPHERE_LIST, the 25 bone joints (5 fingers x carpal, MCP, PIP, DIP, tip)
//   id 2 bones    LINE_LIST, 20 bones (consecutive joints of each finger) + the palm's 4 MCP links
//   id 3 label    TEXT_VIEW_FACING above the palm: the last prediction's label and confidence
// coloured by the classifier's state: rejected (red: the last prediction, within ~recent, was
// below the threshold), recognised (blue: it was accepted), moving (orange: a part at or above
// ~moving_speed), valid and still (green). A frame without a hand deletes the geometry and
// says "no hand" (grey). Published at most ~max_rate times a second (the newest frame), so a
// 120 frames/s stream does not flood rviz. Parameters: config/hand_markers.yaml.
#include <ros/ros.h>
#include <visualization_msgs/MarkerArray.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

#include "sign_hand/HandFrame.h"
#include "sign_hand/Prediction.h"

namespace {

struct Colour {
  float r, g, b;
};
constexpr Colour kValid{0.1f, 0.8f, 0.2f};
constexpr Colour kMoving{1.0f, 0.55f, 0.0f};
constexpr Colour kRecognised{0.15f, 0.4f, 1.0f};
constexpr Colour kRejected{0.9f, 0.1f, 0.1f};
constexpr Colour kNoHand{0.6f, 0.6f, 0.6f};

geometry_msgs::Point point(const float* p) {
  geometry_msgs::Point out;
  out.x = p[0];
  out.y = p[1];
  out.z = p[2];
  return out;
}

double norm(const boost::array<float, 3>& v) {
  return std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
}

class HandMarkers {
 public:
  HandMarkers(ros::NodeHandle& nh, ros::NodeHandle& pnh) {
    max_rate_ = pnh.param("max_rate", 15.0);
    moving_speed_ = pnh.param("moving_speed", 0.010);
    recent_ = pnh.param("recent", 1.0);
    joint_size_ = pnh.param("joint_size", 0.008);
    if (!(max_rate_ > 0.0)) {
      ROS_WARN_NAMED("leap", "hand_markers: ~max_rate must be > 0; using 15");
      max_rate_ = 15.0;
    }
    pub_ = nh.advertise<visualization_msgs::MarkerArray>("hand_markers", 5);
    frame_sub_ = nh.subscribe("hand_data_static", 50, &HandMarkers::onFrame, this);
    prediction_sub_ = nh.subscribe("position_hand", 20, &HandMarkers::onPrediction, this);
  }

 private:
  void onPrediction(const sign_hand::Prediction::ConstPtr& p) {
    last_ = *p;
    have_prediction_ = true;
    last_prediction_time_ = ros::WallTime::now();
  }

  void onFrame(const sign_hand::HandFrame::ConstPtr& f) {
    const ros::WallTime now = ros::WallTime::now();
    if (published_once_ && (now - last_publish_).toSec() < 1.0 / max_rate_) return;
    last_publish_ = now;
    published_once_ = true;
    pub_.publish(markers(*f, now));
  }

  visualization_msgs::Marker base(const sign_hand::HandFrame& f, int id, int type,
                                  const Colour& c) const {
    visualization_msgs::Marker m;
    m.header = f.header;
    m.ns = "hand";
    m.id = id;
    m.type = type;
    m.action = visualization_msgs::Marker::ADD;
    m.pose.orientation.w = 1.0;
    m.color.r = c.r;
    m.color.g = c.g;
    m.color.b = c.b;
    m.color.a = 1.0f;
    m.lifetime = ros::Duration(std::max(0.5, 3.0 / max_rate_));  // stale hands vanish
    return m;
  }

  visualization_msgs::MarkerArray markers(const sign_hand::HandFrame& f, ros::WallTime now) const {
    visualization_msgs::MarkerArray out;
    const bool recent = have_prediction_ && (now - last_prediction_time_).toSec() <= recent_;
    std::string text;
    if (have_prediction_) {
      char buf[96];
      std::snprintf(buf, sizeof buf, "%s %.2f%s", last_.label.c_str(), last_.confidence,
                    last_.rejected ? " (rejected)" : "");
      text = buf;
    }
    if (!f.valid) {
      for (int id = 0; id < 3; ++id) {
        visualization_msgs::Marker m = base(f, id, visualization_msgs::Marker::SPHERE, kNoHand);
        m.action = visualization_msgs::Marker::DELETE;
        out.markers.push_back(m);
      }
      visualization_msgs::Marker label =
          base(f, 3, visualization_msgs::Marker::TEXT_VIEW_FACING, kNoHand);
      label.pose.position.y = 0.2;  // 20 cm above the device
      label.scale.z = 0.02;
      label.text = "no hand";
      out.markers.push_back(label);
      return out;
    }
    bool moving = norm(f.palm_velocity) >= moving_speed_;
    for (const auto& finger : f.fingers)
      moving = moving || norm(finger.tip_velocity) >= moving_speed_;
    const Colour c = recent   ? (last_.rejected ? kRejected : kRecognised)
                     : moving ? kMoving
                              : kValid;

    visualization_msgs::Marker palm = base(f, 0, visualization_msgs::Marker::SPHERE, c);
    palm.pose.position = point(f.palm_position.data());
    palm.scale.x = palm.scale.y = palm.scale.z = 2.5 * joint_size_;
    out.markers.push_back(palm);

    visualization_msgs::Marker joints = base(f, 1, visualization_msgs::Marker::SPHERE_LIST, c);
    joints.scale.x = joints.scale.y = joints.scale.z = joint_size_;
    visualization_msgs::Marker bones = base(f, 2, visualization_msgs::Marker::LINE_LIST, c);
    bones.scale.x = 0.4 * joint_size_;  // line width
    for (const auto& finger : f.fingers) {
      for (int j = 0; j < 5; ++j) joints.points.push_back(point(&finger.joints[3 * j]));
      for (int j = 0; j + 1 < 5; ++j) {
        bones.points.push_back(point(&finger.joints[3 * j]));
        bones.points.push_back(point(&finger.joints[3 * (j + 1)]));
      }
    }
    for (int i = 1; i + 1 < 5; ++i) {  // across the knuckles: index-middle-ring-pinky MCPs
      bones.points.push_back(point(&f.fingers[i].joints[3]));
      bones.points.push_back(point(&f.fingers[i + 1].joints[3]));
    }
    bones.points.push_back(point(&f.fingers[0].joints[0]));  // thumb base to index base
    bones.points.push_back(point(&f.fingers[1].joints[0]));
    out.markers.push_back(joints);
    out.markers.push_back(bones);

    visualization_msgs::Marker label = base(f, 3, visualization_msgs::Marker::TEXT_VIEW_FACING, c);
    label.pose.position = palm.pose.position;
    label.pose.position.y += 0.12;  // above the hand (Leap y is up)
    label.scale.z = 0.02;
    label.text = text.empty() ? (moving ? "moving" : "still") : text;
    out.markers.push_back(label);
    return out;
  }

  double max_rate_ = 15.0, moving_speed_ = 0.010, recent_ = 1.0, joint_size_ = 0.008;
  ros::Publisher pub_;
  ros::Subscriber frame_sub_, prediction_sub_;
  sign_hand::Prediction last_;
  bool have_prediction_ = false;
  ros::WallTime last_prediction_time_, last_publish_;
  bool published_once_ = false;
};

}  // namespace

int main(int argc, char** argv) {
  ros::init(argc, argv, "hand_markers");
  ros::NodeHandle nh;
  ros::NodeHandle pnh("~");
  HandMarkers node(nh, pnh);
  ros::spin();
  return 0;
}
