// Simulated Leap frames: axes, subjects, determinism, the tracking faults, every posture.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "sign_hand/features/posture_feature.h"
#include "sign_hand/preprocess/frame_validation.h"
#include "sign_hand/preprocess/static_gate.h"
#include "sign_hand/sim/leap_simulator.h"
#include "sign_hand/sim/placement.h"
#include "sign_hand/sim/posture_library.h"
#include "sign_hand/sim/posture_solver.h"
#include "sign_hand/sim/robot_performer.h"
#include "sign_hand/sim/static_dataset.h"
#include "test_human_hand.h"

using namespace sign_hand::core;
using namespace sign_hand::sim;

namespace {

constexpr int kThumbF = static_cast<int>(FingerType::kThumb);
constexpr int kPinkyF = static_cast<int>(FingerType::kPinky);
constexpr int kRingF = static_cast<int>(FingerType::kRing);

const HandModel& model() { return sign_hand::test::humanHand(); }

TrackingParams perfect() {
  TrackingParams p;
  p.enabled = false;
  return p;
}

SubjectParams rightHanded(int index = 3) {
  SubjectParams s = makeHumanSubject(index, 1, model().handLength());
  s.side = HandSide::kRight;
  s.style.wrist_roll_offset_rad = 0.0;  // exactly facing the camera unless a posture rotates
  return s;
}

// n frames of one subject holding one posture at a nominal placement.
std::vector<HandFrame> hold(const SubjectParams& subject, const std::string& label,
                            const TrackingParams& tracking, int n,
                            const std::string& position = "centre", std::uint64_t seed = 5,
                            Mode mode = Mode::kHri) {
  const PostureSolver solver(model());
  const PostureSpec& spec = postureSpec(mode, label);
  const HandPose pose = solver.solve(spec, subject);
  const double roll = solver.wristRoll(spec, subject);
  const HandPlacement place = nominalPlacement(position, 0.35, roll, subject.side);
  LeapSimulator leap(model(), subject, tracking, seed);
  leap.beginRecording(n);
  std::vector<HandFrame> out;
  for (int i = 0; i < n; ++i) out.push_back(leap.step(pose, place, roll));
  return out;
}

std::vector<double> feature9(const HandFrame& f) {
  static const ThesisDistanceFeature kFeature;
  return static_cast<const PostureFeature&>(kFeature).compute(f);
}

double thumbTo(const HandFrame& f, int finger) {
  return (f.fingers[kThumbF].tip_position - f.fingers[finger].tip_position).norm();
}

}  // namespace

TEST(SimFrames, HandUpPalmToCameraIsInLeapAxes) {
  const HandFrame f = hold(rightHanded(), "5", perfect(), 3)[2];
  ASSERT_TRUE(f.valid);
  EXPECT_EQ(f.side, HandSide::kRight);
  EXPECT_EQ(f.hands_in_view, 1);
  EXPECT_TRUE(f.palm_normal.isApprox(Vec3(0, -1, 0), 1e-9));
  EXPECT_TRUE(f.hand_direction.isApprox(Vec3(0, 0, -1), 1e-9));
  EXPECT_NEAR(f.palm_position.y(), 0.35, 1e-9);
  // Fingers point up (-z) from the palm; a right hand's thumb is on -x, its pinky on +x.
  EXPECT_LT(f.fingers[2].tip_position.z(), f.palm_position.z() - 0.08);
  EXPECT_LT(f.fingers[kThumbF].tip_position.x(), -0.03);
  EXPECT_GT(f.fingers[kPinkyF].tip_position.x(), 0.01);
  for (const Finger& fi : f.fingers) {
    EXPECT_NEAR(fi.direction.norm(), 1.0, 1e-9);
    EXPECT_TRUE(fi.is_extended);
    EXPECT_EQ(fi.tip_position, fi.joints[kTip]);
  }
}

TEST(SimFrames, LeftHandIsMirroredAndReportedLeft) {
  SubjectParams s = rightHanded();
  s.side = HandSide::kLeft;
  const HandFrame f = hold(s, "5", perfect(), 1)[0];
  EXPECT_EQ(f.side, HandSide::kLeft);
  EXPECT_TRUE(f.palm_normal.isApprox(Vec3(0, -1, 0), 1e-9));
  EXPECT_GT(f.fingers[kThumbF].tip_position.x(), 0.03);
  EXPECT_LT(f.fingers[kPinkyF].tip_position.x(), -0.01);
}

TEST(SimFrames, RecordingPositionsAre45DegreesOffAxisFacingTheDevice) {
  const SubjectParams s = rightHanded();
  struct Case {
    const char* name;
    Vec3 dir;
  };
  const double c = std::sqrt(0.5);
  for (const Case& k : {Case{"up", Vec3(0, c, -c)}, Case{"down", Vec3(0, c, c)},
                        Case{"left", Vec3(-c, c, 0)}, Case{"right", Vec3(c, c, 0)}}) {
    const HandFrame f = hold(s, "5", perfect(), 1, k.name)[0];
    EXPECT_TRUE(f.palm_position.isApprox(0.35 * k.dir, 1e-9)) << k.name;
    EXPECT_TRUE(f.palm_normal.isApprox(-k.dir, 1e-9)) << k.name;  // facing the device
    EXPECT_NEAR(f.hand_direction.dot(f.palm_normal), 0.0, 1e-9) << k.name;
  }
  EXPECT_THROW(nominalPlacement("behind", 0.35, 0.0), std::invalid_argument);
}

TEST(SimFrames, WristRotationOfZeroCAndX) {
  const SubjectParams s = rightHanded();
  auto off_camera_deg = [&](const char* label) {
    const HandFrame f = hold(s, label, perfect(), 1)[0];
    return std::acos(-f.palm_normal.y()) * 180.0 / M_PI;
  };
  EXPECT_NEAR(off_camera_deg("0"), 67.5, 22.5);
  EXPECT_NEAR(off_camera_deg("C"), 45.0, 5.0);
  EXPECT_NEAR(off_camera_deg("X"), 45.0, 5.0);
  EXPECT_LT(off_camera_deg("5"), 1.0);
}

TEST(SimFrames, SameSeedSameFramesOtherSeedOtherFrames) {
  const SubjectParams s = rightHanded();
  const auto a = hold(s, "7", TrackingParams{}, 400, "left", 11);
  const auto b = hold(s, "7", TrackingParams{}, 400, "left", 11);
  const auto c = hold(s, "7", TrackingParams{}, 400, "left", 12);
  ASSERT_EQ(a.size(), b.size());
  bool differs = false;
  for (std::size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a[i].valid, b[i].valid);
    EXPECT_EQ(a[i].palm_position, b[i].palm_position);
    EXPECT_EQ(a[i].fingers[3].tip_position, b[i].fingers[3].tip_position);
    differs = differs || a[i].palm_position != c[i].palm_position;
  }
  EXPECT_TRUE(differs);
}

TEST(SimFrames, SubjectsDiffer) {
  const double ref = model().handLength();
  std::vector<double> lengths;
  int left = 0;
  for (int i = 0; i < 40; ++i) {
    const SubjectParams s = makeHumanSubject(i, 1, ref);
    EXPECT_EQ(s.id, subjectId(Mode::kHri, i));
    lengths.push_back(s.shape.scale * ref);  // before the per-finger proportions
    left += s.side == HandSide::kLeft;
    for (double f : s.shape.finger_length) EXPECT_NEAR(f, 1.0, 0.06 + 1e-12);
  }
  const auto [mn, mx] = std::minmax_element(lengths.begin(), lengths.end());
  EXPECT_GE(*mn, 0.16 - 1e-9);
  EXPECT_LE(*mx, 0.21 + 1e-9);
  EXPECT_GT(*mx - *mn, 0.025);  // children to large adults
  EXPECT_GT(left, 0);
  EXPECT_LT(left, 20);
  // A subject is a function of (seed, index) only.
  EXPECT_EQ(makeHumanSubject(12, 1, ref).shape.scale, makeHumanSubject(12, 1, ref).shape.scale);
  EXPECT_NE(makeHumanSubject(12, 1, ref).shape.scale, makeHumanSubject(12, 2, ref).shape.scale);
  // ... and their 9-D features for the same posture differ.
  const auto fa = feature9(hold(rightHanded(1), "4", perfect(), 1)[0]);
  const auto fb = feature9(hold(rightHanded(2), "4", perfect(), 1)[0]);
  double diff = 0.0;
  for (int i = 0; i < 9; ++i) diff = std::max(diff, std::abs(fa[i] - fb[i]));
  EXPECT_GT(diff, 0.002);
}

TEST(SimFrames, NoiseOffHeldPostureIsStill) {
  const StaticGate gate;
  for (const auto& f : hold(rightHanded(), "3", perfect(), 240)) {
    ASSERT_TRUE(f.valid);
    EXPECT_TRUE(gate.isStill(f)) << StaticGate::maxSpeed(f);
    EXPECT_DOUBLE_EQ(f.confidence, 1.0);
  }
}

TEST(SimFrames, NoisyHeldPostureIsMostlyButNotAlwaysBelowTheGate) {
  const StaticGate gate;
  int valid = 0, still = 0;
  for (int subject = 0; subject < 6; ++subject) {
    for (const auto& f :
         hold(rightHanded(subject), "B", TrackingParams{}, 1200, "centre", 100 + subject)) {
      if (!f.valid) continue;
      ++valid;
      still += gate.isStill(f);
      EXPECT_LT(f.palm_velocity.norm(), 0.25);
    }
  }
  const double share = static_cast<double>(still) / valid;
  EXPECT_GT(share, 0.6);
  EXPECT_LT(share, 0.99);
}

TEST(SimFrames, TrackingNoiseIsAboutAMillimetreAtTheCentreAndGrowsOffAxis) {
  auto spread_mm = [](const std::vector<HandFrame>& frames) {
    // Tip-to-palm distance varies only through per-finger and per-joint noise and jitter.
    std::vector<double> d;
    for (const auto& f : frames)
      if (f.valid) d.push_back((f.fingers[2].tip_position - f.palm_position).norm());
    double mean = 0.0, var = 0.0;
    for (double x : d) mean += x / d.size();
    for (double x : d) var += (x - mean) * (x - mean) / d.size();
    return std::sqrt(var) * 1000.0;
  };
  TrackingParams p;
  p.jitter_rate_hz = 0.0;
  p.occlusion_rate_hz = p.extended_snap_rate_hz = 0.0;
  const double centre = spread_mm(hold(rightHanded(), "5", p, 2400, "centre"));
  const double side = spread_mm(hold(rightHanded(), "5", p, 2400, "right"));
  EXPECT_GT(centre, 0.3);
  EXPECT_LT(centre, 2.5);
  EXPECT_GT(side, centre);
}

TEST(SimFrames, DropoutsGiveRunsOfInvalidFrames) {
  TrackingParams p;
  p.edge_dropout_probability = 1.0;
  const auto frames = hold(rightHanded(), "5", p, 600);
  int invalid = 0;
  for (const auto& f : frames) {
    if (f.valid) continue;
    ++invalid;
    EXPECT_EQ(validateFrame(f), FrameDefect::kNotValid);
    EXPECT_EQ(f.hands_in_view, 0);
  }
  EXPECT_GE(invalid, 2);
  // The first edge run starts within edge_window_s of the start, the last ends near the end.
  int first_invalid = -1, last_invalid = -1;
  for (int i = 0; i < static_cast<int>(frames.size()); ++i) {
    if (frames[i].valid) continue;
    if (first_invalid < 0) first_invalid = i;
    last_invalid = i;
  }
  EXPECT_LT(first_invalid, static_cast<int>(p.edge_window_s * p.fps));
  EXPECT_GT(last_invalid, static_cast<int>(frames.size() - p.edge_window_s * p.fps) - 1);
  // Frame ids and stamps advance through a dropout.
  for (std::size_t i = 1; i < frames.size(); ++i) {
    EXPECT_EQ(frames[i].frame_id, frames[i - 1].frame_id + 1);
    EXPECT_NEAR(frames[i].stamp - frames[i - 1].stamp, 1.0 / 120.0, 1e-9);
  }
}

TEST(SimFrames, JitterBurstsBreakTheGateAtTheFingertips) {
  TrackingParams p;
  p.jitter_rate_hz = 2.0;
  p.adjustment_rate_hz = 0.0;
  p.dropout_rate_hz = p.edge_dropout_probability = 0.0;
  double fastest_tip = 0.0, fastest_palm = 0.0;
  for (const auto& f : hold(rightHanded(), "5", p, 1200)) {
    for (const Finger& fi : f.fingers) fastest_tip = std::max(fastest_tip, fi.tip_velocity.norm());
    fastest_palm = std::max(fastest_palm, f.palm_velocity.norm());
  }
  EXPECT_GT(fastest_tip, 0.010);
  EXPECT_GT(fastest_tip, 2.0 * fastest_palm);
}

TEST(SimFrames, EveryPostureOfBothModesRendersValidFrames) {
  for (Mode mode : {Mode::kHri, Mode::kRri}) {
    StaticDatasetConfig c;
    c.mode = mode;
    c.subjects = 3;
    c.frames_per_position = 2;
    c.tracking.enabled = false;
    const auto frames = generateStaticDataset(model(), c);
    ASSERT_EQ(frames.size(), 3u * postureLabels(mode).size() * (mode == Mode::kHri ? 5u : 1u) * 2u);
    for (const auto& lf : frames) {
      std::string field;
      EXPECT_EQ(validateFrame(lf.frame, {}, &field), FrameDefect::kNone)
          << modeName(mode) << " " << lf.label << " " << lf.subject << ": " << field;
      for (const Finger& fi : lf.frame.fingers)
        for (const Vec3& j : fi.joints) EXPECT_TRUE(j.allFinite());
    }
  }
  EXPECT_THROW(postureSpec(Mode::kRri, "B"), std::invalid_argument);  // HRI only (thesis 4.1.1)
}

TEST(SimFrames, ThumbTouchesTheFingerItShould) {
  const SubjectParams s = rightHanded();
  const struct {
    const char* label;
    int finger;
  } touches[] = {{"6", 4}, {"7", 3}, {"8", 2}, {"9", 1}, {"F", 1}, {"0", 2}};
  for (const auto& t : touches) {
    const HandFrame f = hold(s, t.label, perfect(), 1)[0];
    EXPECT_LT(thumbTo(f, t.finger), 0.016) << t.label;
    for (int other = 1; other < 5; ++other)
      if (other != t.finger && std::string(t.label) != "0") {
        EXPECT_GT(thumbTo(f, other), 0.03) << t.label;
      }
  }
}

// Robot A (RRI) is rendered from urdf/robot_hand.urdf at config/poses.yaml's commands.
std::vector<LabelledFrame> robotHolds(const std::vector<std::string>& labels) {
  StaticDatasetConfig c;
  c.mode = Mode::kRri;
  c.subjects = 1;
  c.frames_per_position = 1;
  c.labels = labels;
  c.tracking.enabled = false;
  c.robot = RobotPerformer::load(std::string(SIGN_HAND_SOURCE_DIR) + "/urdf/robot_hand.urdf",
                                 std::string(SIGN_HAND_SOURCE_DIR) + "/config/poses.yaml");
  return generateStaticDataset(model(), c);
}

TEST(SimFrames, RobotThumbCannotReachThePinkyInSix) {
  const auto frames = robotHolds({"6", "Y"});
  ASSERT_EQ(frames.size(), 2u);
  EXPECT_EQ(frames[0].frame.side, HandSide::kLeft);
  // thesis 4.1: thumb and pinky fail to meet; the pinky is curled, the thumb across the fingers.
  EXPECT_GT(thumbTo(frames[0].frame, kPinkyF), 0.04);
  EXPECT_FALSE(frames[0].frame.fingers[kPinkyF].is_extended);
  EXPECT_TRUE(frames[1].frame.fingers[kPinkyF].is_extended);  // Y: thumb and pinky out
  EXPECT_TRUE(frames[1].frame.fingers[kThumbF].is_extended);
}

TEST(SimFrames, HumanRingFingerIsDraggedForwardInSixAndEightButNotTheRobots) {
  const PostureSolver solver(model());
  auto ring_flexion = [&](const SubjectParams& s, Mode mode, const char* label) {
    const HandPose pose = solver.solve(postureSpec(mode, label), s);
    const FingerAngles& q = pose.fingers[kRingF];
    return q[kBase] + q[kMid];
  };
  const SubjectParams human = rightHanded();
  EXPECT_GT(ring_flexion(human, Mode::kHri, "6"), ring_flexion(human, Mode::kHri, "5") + 0.2);
  EXPECT_GT(ring_flexion(human, Mode::kHri, "8"), ring_flexion(human, Mode::kHri, "5") + 0.2);
  // The robot's ring finger has its own tendon: open in 6 exactly as in 5.
  const auto robot = robotHolds({"5", "6"});
  const auto& ring5 = robot[0].frame.fingers[kRingF];
  const auto& ring6 = robot[1].frame.fingers[kRingF];
  EXPECT_NEAR((ring5.tip_position - ring5.joints[kMcp]).norm(),
              (ring6.tip_position - ring6.joints[kMcp]).norm(), 0.002);  // servo repeatability
}

TEST(SimFrames, NineDFeatureSeparatesOneFromFive) {
  for (int subject = 0; subject < 5; ++subject) {
    const auto one = feature9(hold(rightHanded(subject), "1", perfect(), 1)[0]);
    const auto five = feature9(hold(rightHanded(subject), "5", perfect(), 1)[0]);
    // Middle, ring and pinky tips are far nearer the palm in 1 than in 5; the index is not.
    for (int i : {2, 3, 4})
      EXPECT_LT(one[i], five[i] - 0.04) << "subject " << subject << " dim " << i;
    EXPECT_NEAR(one[1], five[1], 0.01);
  }
}
