// Simulated signers: who holds the hand in front of the camera, and how they sign.
//
// A subject is fully determined by (seed, index): subject s10 of seed 1 is the same hand
// whichever range of subjects a dataset asks for, so training (s00-s09) and test (s10-s19)
// sets made with one seed never share a hand.
#pragma once

#include <array>
#include <cstdint>
#include <stdexcept>
#include <string>

#include "sign_hand/frame.h"
#include "sign_hand/sim/hand_model.h"

namespace sign_hand::sim {

// The two posture sets of thesis 4.1: a human signs (HRI) or the robot hand signs (RRI).
enum class Mode { kHri, kRri };
const char* modeName(Mode mode);  // "hri", "rri"
// Throws std::invalid_argument naming the accepted values.
Mode parseMode(const std::string& name);

// How a subject forms postures, on top of the library's targets.
struct PostureStyle {
  double curl_gain = 1.0;  // how far curled fingers close (fist tightness), x targets
  std::array<double, core::kFingerCount> flex_offset_rad{};  // habitual flexion of extended fingers
  double spread_gain = 1.0;      // x the targets' abduction (finger spread)
  double dip_ratio = 2.0 / 3.0;  // DIP = ratio x PIP where a posture leaves DIP coupled
  core::Vec3 thumb_reach_offset_m =
      core::Vec3::Zero();               // where the thumb lands on its target, palm frame
  double thumb_angle_offset_rad = 0.0;  // on free (not reaching) thumb angles
  // Enslaving of neighbouring fingers (thesis 4.1: the ring finger bends when the middle or
  // the little finger bends): a finger that should be straight flexes by this fraction of
  // its flexing neighbour's flexion.
  double ring_coupling = 0.35;         // ring <- max(middle, pinky)
  double pinky_coupling = 0.12;        // pinky <- ring
  double middle_coupling = 0.08;       // middle <- ring
  double wrist_roll_offset_rad = 0.0;  // habitual forearm rotation
  double repeat_sd_rad = 0.035;        // joint-angle spread between two recordings of a posture
  // Per-posture habits (issue 10 item 6: handshapes that differ in style, not only in size):
  // each of the signer's postures gets offsets of its own, drawn from (posture_style_seed,
  // label), so a signer's "C" is always a little more closed, their "L" thumb always a little
  // lower, in every recording. All 0: no per-posture habits (the plain datasets).
  double posture_closure_sd = 0.0;        // relative, x the posture's finger flexions
  double posture_flex_sd_rad = 0.0;       // per long finger, on MCP (half of it on PIP)
  double posture_spread_sd_rad = 0.0;     // per long finger, on MCP abduction
  double posture_thumb_sd_rad = 0.0;      // per thumb joint
  double posture_thumb_reach_sd_m = 0.0;  // per axis, where a reaching thumb lands (reference size)
  std::uint64_t posture_style_seed = 0;
};

// One signer's habits for one posture (PostureStyle's posture_* spreads drawn for a label).
struct PostureHabit {
  double closure = 0.0;                               // relative
  std::array<double, core::kFingerCount> flex_rad{};  // long fingers (thumb entry unused)
  std::array<double, core::kFingerCount> spread_rad{};
  std::array<double, 4> thumb_rad{};  // per thumb degree of freedom
  core::Vec3 thumb_reach_m = core::Vec3::Zero();
};
// Deterministic in (style.posture_style_seed, label): the same for every recording.
PostureHabit postureHabit(const PostureStyle& style, const std::string& label);

// Where a subject habitually holds the hand relative to the thesis' nominal 0.35 m.
struct PlacementHabit {
  double distance_m = 0.35;
  double distance_sd_m = 0.012;      // recording to recording
  double direction_sd_rad = 0.04;    // of the palm position about the nominal direction
  double orientation_sd_rad = 0.06;  // tilt of the palm away from facing the device
  // Orientation habit (issue 10 item 6; the "orientation_habits" effect, placement.h's
  // withOrientationHabit): the signer's own turn of the hand about the posture's nominal
  // orientation, in the hand's frame, rad: yaw about the palm normal, pitch about the side
  // axis, roll about the hand direction (yaw and roll mirrored for a left hand, as the wrist
  // roll is). All zero (the plain sets, the robot): the thesis' hand, facing the device.
  core::Vec3 orientation_offset_rad = core::Vec3::Zero();  // yaw, pitch, roll
  double orientation_jitter_sd_rad = 0.0;  // per recording, each of the three, on top
  // Palms turned away: with this probability per recording the forearm is rolled by
  // palm_away_roll_rad more, so the palm faces more or less away from the device.
  double palm_away_probability = 0.0;
  double palm_away_roll_rad = 0.0;
  bool hasOrientationHabit() const {
    return !orientation_offset_rad.isZero() || orientation_jitter_sd_rad > 0.0 ||
           palm_away_probability > 0.0;
  }
};

struct SubjectParams {
  std::string id;  // "s03", "robot00"; the frame files' subject column
  core::HandSide side = core::HandSide::kRight;
  HandShape shape;
  PostureStyle style;
  PlacementHabit placement;
  // Robot-like: no enslaving, no self-occlusion faults (its rigid fingers do not hide each
  // other the way soft ones do), no abduction, and the thumb's reach limited as the thesis'
  // 3D-printed hand's is (digit 6: thumb and pinky fail to meet).
  bool robot = false;
  double thumb_cmc_flexion_max_rad = 1e9;  // below the URDF limit for a robot
  double thumb_cmc_abduction_max_rad = 1e9;
  double finger_flexion_max_rad = 1e9;  // per joint, long fingers
};

// The population human subjects are drawn from. Defaults: adult and child hands (hand length
// 0.16-0.21 m), per-finger proportions +-6 %, some left-handed signers.
struct SubjectVariation {
  double hand_length_mean_m = 0.184;
  double hand_length_sd_m = 0.013;
  double hand_length_min_m = 0.160;
  double hand_length_max_m = 0.210;
  double finger_length_sd = 0.025;    // relative
  double finger_length_limit = 0.06;  // relative, +-
  double palm_width_sd = 0.04;        // relative
  double palm_width_limit = 0.10;
  double left_handed_probability = 0.15;
  double curl_gain_min = 0.85, curl_gain_max = 1.08;
  double flex_offset_sd_rad = 0.06;
  double spread_gain_min = 0.65, spread_gain_max = 1.35;
  double dip_ratio_min = 0.58, dip_ratio_max = 0.75;
  double thumb_reach_offset_sd_m = 0.004;
  double thumb_angle_offset_sd_rad = 0.08;
  double ring_coupling_min = 0.22, ring_coupling_max = 0.50;
  double pinky_coupling_min = 0.05, pinky_coupling_max = 0.20;
  double middle_coupling_min = 0.03, middle_coupling_max = 0.12;
  double wrist_roll_offset_sd_rad = 0.08;
  double distance_mean_m = 0.35, distance_sd_m = 0.015;  // thesis: "approximately 35 cm"
  double distance_min_m = 0.31, distance_max_m = 0.39;
  // Per-posture habits (PostureStyle::posture_*), off in the plain datasets. Magnitudes are
  // assumptions (docs/simulator.md): about 7 deg per joint and 12 % of a posture's flexion
  // between two signers' versions of one handshape, the thumb freest (about 9 deg, 6 mm).
  bool posture_styles = false;
  double posture_closure_sd = 0.12;
  double posture_flex_sd_rad = 0.12;
  double posture_spread_sd_rad = 0.06;
  double posture_thumb_sd_rad = 0.15;
  double posture_thumb_reach_sd_m = 0.006;
  // Orientation variety per signer and palms turned away (PlacementHabit's orientation_*,
  // palm_away_*), off in the plain datasets. Neither the thesis nor the reference file gives a
  // spread (thesis 4.1.2 asks that "the normal of the hand's palm always direct to the camera";
  // its postures C, X and 0 roll the wrist by 45-90 deg): the numbers are assumptions
  // (docs/simulator.md). A signer's habitual turn: sd 10 deg per axis, clamped at 2.5 sd;
  // 5 deg more from recording to recording. One signer in five holds the palm turned away in
  // half of their recordings, by 100-160 deg of forearm roll; everyone else in 3 % of them.
  bool orientation_habits = false;
  double orientation_offset_sd_rad = 10.0 * 0.017453292519943295;
  double orientation_jitter_sd_rad = 5.0 * 0.017453292519943295;
  double palm_away_signer_probability = 0.2;
  double palm_away_recording_probability = 0.5;  // for those signers
  double palm_away_others_probability = 0.03;    // for everyone else
  double palm_away_roll_min_rad = 100.0 * 0.017453292519943295;
  double palm_away_roll_max_rad = 160.0 * 0.017453292519943295;
};

// "s" + two digits for humans ("s07"), "robot" + two digits for robot sessions.
std::string subjectId(Mode mode, int index);

// reference_hand_length_m: the model's own hand length (HandModel::handLength()), which the
// drawn hand length is divided by to give the scale.
SubjectParams makeHumanSubject(int index, std::uint64_t seed, double reference_hand_length_m,
                               const SubjectVariation& variation = {});

// The thesis' robot hand: one fixed hand (a left hand, as in the thesis' RRI figures) whose
// sessions differ only in where it was mounted; index and seed vary that mounting. Its frames
// are rendered from urdf/robot_hand.urdf at its own size (scale 1; the reference length is
// not used) by RobotPerformer.
SubjectParams makeRobotSubject(int index, std::uint64_t seed, double reference_hand_length_m);

// HRI -> human subjects, RRI -> the robot.
SubjectParams makeSubject(Mode mode, int index, std::uint64_t seed, double reference_hand_length_m,
                          const SubjectVariation& variation = {});

}  // namespace sign_hand::sim
