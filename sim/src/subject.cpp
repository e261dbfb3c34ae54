#include "sign_hand/sim/subject.h"

#include <algorithm>
#include <cstdio>

#include "sign_hand/sim/random.h"

namespace sign_hand::sim {

const char* modeName(Mode mode) { return mode == Mode::kRri ? "rri" : "hri"; }

Mode parseMode(const std::string& name) {
  if (name == "hri") return Mode::kHri;
  if (name == "rri") return Mode::kRri;
  throw std::invalid_argument("unknown mode '" + name + "' (expected hri or rri)");
}

std::string subjectId(Mode mode, int index) {
  char buf[32];
  std::snprintf(buf, sizeof buf, mode == Mode::kRri ? "robot%02d" : "s%02d", index);
  return buf;
}

SubjectParams makeHumanSubject(int index, std::uint64_t seed, double reference_hand_length_m,
                               const SubjectVariation& v) {
  Rng rng = Rng::derive(seed, "human_subject", static_cast<std::uint64_t>(index));
  SubjectParams s;
  s.id = subjectId(Mode::kHri, index);
  s.side = rng.chance(v.left_handed_probability) ? core::HandSide::kLeft : core::HandSide::kRight;

  const double length = std::clamp(rng.normal(v.hand_length_mean_m, v.hand_length_sd_m),
                                   v.hand_length_min_m, v.hand_length_max_m);
  s.shape.scale = length / reference_hand_length_m;
  for (double& f : s.shape.finger_length)
    f = 1.0 + rng.clampedNormal(0.0, v.finger_length_sd, v.finger_length_limit);
  s.shape.palm_width = 1.0 + rng.clampedNormal(0.0, v.palm_width_sd, v.palm_width_limit);

  PostureStyle& st = s.style;
  st.curl_gain = rng.uniform(v.curl_gain_min, v.curl_gain_max);
  for (double& o : st.flex_offset_rad)
    o = rng.clampedNormal(0.0, v.flex_offset_sd_rad, 2.5 * v.flex_offset_sd_rad);
  st.spread_gain = rng.uniform(v.spread_gain_min, v.spread_gain_max);
  st.dip_ratio = rng.uniform(v.dip_ratio_min, v.dip_ratio_max);
  for (int i = 0; i < 3; ++i)
    st.thumb_reach_offset_m[i] =
        rng.clampedNormal(0.0, v.thumb_reach_offset_sd_m, 2.0 * v.thumb_reach_offset_sd_m);
  st.thumb_angle_offset_rad =
      rng.clampedNormal(0.0, v.thumb_angle_offset_sd_rad, 2.0 * v.thumb_angle_offset_sd_rad);
  st.ring_coupling = rng.uniform(v.ring_coupling_min, v.ring_coupling_max);
  st.pinky_coupling = rng.uniform(v.pinky_coupling_min, v.pinky_coupling_max);
  st.middle_coupling = rng.uniform(v.middle_coupling_min, v.middle_coupling_max);
  st.wrist_roll_offset_rad =
      rng.clampedNormal(0.0, v.wrist_roll_offset_sd_rad, 2.0 * v.wrist_roll_offset_sd_rad);

  s.placement.distance_m = std::clamp(rng.normal(v.distance_mean_m, v.distance_sd_m),
                                      v.distance_min_m, v.distance_max_m);
  if (v.posture_styles) {
    // A stream of its own: switching the habits on leaves every other draw of the subject.
    st.posture_closure_sd = v.posture_closure_sd;
    st.posture_flex_sd_rad = v.posture_flex_sd_rad;
    st.posture_spread_sd_rad = v.posture_spread_sd_rad;
    st.posture_thumb_sd_rad = v.posture_thumb_sd_rad;
    st.posture_thumb_reach_sd_m = v.posture_thumb_reach_sd_m;
    st.posture_style_seed =
        Rng::derive(seed, "posture_style", static_cast<std::uint64_t>(index)).bits();
  }
  if (v.orientation_habits) {
    // Its own stream too: the hand, the style and the placement above stay what they were.
    Rng orient = Rng::derive(seed, "orientation_habit", static_cast<std::uint64_t>(index));
    PlacementHabit& h = s.placement;
    for (int i = 0; i < 3; ++i)
      h.orientation_offset_rad[i] =
          orient.clampedNormal(0.0, v.orientation_offset_sd_rad, 2.5 * v.orientation_offset_sd_rad);
    h.orientation_jitter_sd_rad = v.orientation_jitter_sd_rad;
    const bool away = orient.chance(v.palm_away_signer_probability);
    h.palm_away_probability =
        std::min(1.0, away ? v.palm_away_recording_probability : v.palm_away_others_probability);
    h.palm_away_roll_rad = (orient.chance(0.5) ? 1.0 : -1.0) *
                           orient.uniform(v.palm_away_roll_min_rad, v.palm_away_roll_max_rad);
  }
  return s;
}

SubjectParams makeRobotSubject(int index, std::uint64_t seed, double reference_hand_length_m) {
  Rng rng = Rng::derive(seed, "robot_subject", static_cast<std::uint64_t>(index));
  SubjectParams s;
  s.id = subjectId(Mode::kRri, index);
  s.robot = true;
  s.side = core::HandSide::kLeft;
  // Rendered from its own URDF (urdf/robot_hand.urdf), which is the printed hand at its size.
  (void)reference_hand_length_m;
  s.shape.scale = 1.0;
  PostureStyle& st = s.style;
  st.curl_gain = 0.85;  // the printed fingers stop short of a tight fist
  st.spread_gain = 0.0;
  st.dip_ratio = 0.8;  // one tendon per finger bends its joints together
  st.ring_coupling = st.pinky_coupling = st.middle_coupling = 0.0;
  st.repeat_sd_rad = 0.015;  // servos repeat better than people
  s.thumb_cmc_flexion_max_rad = 0.45;
  s.thumb_cmc_abduction_max_rad = 0.70;
  s.finger_flexion_max_rad = 1.35;
  // Sessions differ only in the mounting: a few millimetres and degrees.
  s.placement.distance_m = 0.35 + rng.clampedNormal(0.0, 0.01, 0.02);
  s.placement.distance_sd_m = 0.003;
  s.placement.direction_sd_rad = 0.015;
  s.placement.orientation_sd_rad = 0.02;
  st.wrist_roll_offset_rad = rng.clampedNormal(0.0, 0.03, 0.06);
  return s;
}

SubjectParams makeSubject(Mode mode, int index, std::uint64_t seed, double reference_hand_length_m,
                          const SubjectVariation& variation) {
  return mode == Mode::kRri ? makeRobotSubject(index, seed, reference_hand_length_m)
                            : makeHumanSubject(index, seed, reference_hand_length_m, variation);
}

PostureHabit postureHabit(const PostureStyle& st, const std::string& label) {
  PostureHabit h;
  Rng rng = Rng::derive(st.posture_style_seed, "posture_habit:" + label);
  // Clamped at 2.5 sd: a habit, never a different handshape.
  auto draw = [&](double sd) { return sd > 0.0 ? rng.clampedNormal(0.0, sd, 2.5 * sd) : 0.0; };
  h.closure = draw(st.posture_closure_sd);
  for (int f = 1; f < core::kFingerCount; ++f) {
    h.flex_rad[f] = draw(st.posture_flex_sd_rad);
    h.spread_rad[f] = draw(st.posture_spread_sd_rad);
  }
  for (double& t : h.thumb_rad) t = draw(st.posture_thumb_sd_rad);
  for (int a = 0; a < 3; ++a) h.thumb_reach_m[a] = draw(st.posture_thumb_reach_sd_m);
  return h;
}

}  // namespace sign_hand::sim
