#include "sign_hand/ros/classifier_params.h"

namespace sign_hand {

core::ParamTable ClassifierNodeConfig::params() {
  using namespace core;
  StaticRecogniserOptions& r = recogniser;
  GestureSpotterOptions& s = spotter;
  ParamTable t;
  // The models.
  t.add("model_path", &model_path, "posture model file (config/models/*.model)")
      .add("model_retry_period", &model_retry_period, "s between attempts to load a model",
           positive())
      .add("rejection_threshold", &rejection_threshold, "< 0: the model's own; else 0..1",
           negativeOrInRange(0.0, 1.0))
      // Pre-processing (thesis 4.2 / 4.5).
      .add("static_max_speed", &r.gate.max_speed, "m/s: below it a frame is a held posture",
           positive())
      .add("average_window", &r.average_window_s,
           "s of still frames averaged before classifying (0: none)", nonNegative())
      .add("average_drift_ride_out", &r.drift_ride_out_s,
           "s of drift (under rearm_speed) a still run's averaging rides out", nonNegative())
      .add("average_blip_ride_out", &r.blip_ride_out_s,
           "s of one fingertip's tracking blip a still run (and a hold) rides out", nonNegative())
      .add("blip_rise", &r.blip_rise_s,
           "s within which a blipping fingertip goes from the gate to rearm_speed", nonNegative())
      .add("reject_multiple_hands", &r.validation.reject_multiple_hands,
           "drop frames with more than one hand")
      // Post-processing: one event per held posture.
      // Plausibility gates of validation: out-of-range frames are invalid, counted by reason.
      .add("range_min_x", &r.validation.range_min.x(),
           "m, device frame: the box every position "
           "(palm, tips, joints) lies in")
      .add("range_min_y", &r.validation.range_min.y(), "m")
      .add("range_min_z", &r.validation.range_min.z(), "m")
      .add("range_max_x", &r.validation.range_max.x(), "m")
      .add("range_max_y", &r.validation.range_max.y(), "m")
      .add("range_max_z", &r.validation.range_max.z(), "m")
      .add("max_bone_length", &r.validation.max_bone_length, "m, any finger bone", positive())
      .add("min_palm_width", &r.validation.min_palm_width, "m, palm width at least", nonNegative())
      .add("max_palm_width", &r.validation.max_palm_width, "m, palm width at most", positive())
      .add("max_frame_speed", &r.validation.max_speed, "m/s, palm and fingertips", positive())
      // Stream order: a jump beyond these is a discontinuity (reset, count, go on).
      .add("stream_max_jump", &r.order.max_jump_s, "s the id and stamp may disagree by", positive())
      .add("stream_max_id_back", &stream_max_id_back, "frame ids lower than the last: a restart",
           atLeast(1))
      .add("stream_max_dropped_run", &r.order.max_dropped_run,
           "out-of-order frames dropped in a row at most", atLeast(0))
      .add("debounce_window", &r.debounce.window_frames, "classified frames considered", atLeast(1))
      .add("debounce_min_fraction", &r.debounce.min_fraction,
           "share of the window one label must hold", inRange(0.0, 1.0))
      .add("rearm_after", &r.debounce.rearm_after_s,
           "s of transition-like motion that lets a posture count again", nonNegative())
      .add("rearm_after_absence", &r.debounce.rearm_after_absence_s,
           "s without a usable hand that does the same", nonNegative())
      .add("rearm_speed", &r.rearm_speed, "m/s: a part this fast moves like a transition",
           positive())
      .add("rearm_moving_parts", &r.rearm_moving_parts,
           "parts (palm + 5 fingertips) that must move so", inRange(1, 6))
      .add("queue_size", &queue_size, "frames buffered on each subscription", atLeast(1))
      .add("status_period", &status_period, "s between status lines", positive())
      .add("diagnostic_period", &diagnostic_period, "s between /diagnostics updates", positive())
      .add("verbose", &verbose, "log each recognised posture and gesture")
      // Dynamic gestures (thesis ch. 5).
      .add("gesture_model_path", &gesture_model_path, "ND-DTW model; \"\": postures only")
      .add("gesture_rejection_gamma", &gesture_rejection_gamma, "< 0: the model's own")
      .add("gesture_sample_period", &s.sample_period_s, "s between resampled frames", positive())
      .add("gesture_min_duration", &s.min_duration_s, "s, shortest window tried", positive())
      .add("gesture_max_duration", &s.max_duration_s, "s, longest window tried", positive())
      .add("gesture_duration_step", &s.duration_step_s, "s between window lengths", positive())
      .add("gesture_evaluate_period", &s.evaluate_period_s, "s between evaluations", nonNegative())
      .add("gesture_min_moving_fraction", &s.min_moving_fraction,
           "share of a window's frames that must move", inRange(0.0, 1.0))
      .add("gesture_confirm_after", &s.confirm_after_s, "s a candidate must stay unbeaten",
           nonNegative())
      .add("gesture_refractory_overlap", &s.refractory_overlap_s,
           "s a later gesture may overlap a reported one", nonNegative())
      .add("gesture_repeat_gap", &s.repeat_gap_s,
           "s after a report within which the same gesture again must fit better; < 0: off")
      .add("gesture_end_settle", &s.end_settle_s, "s a candidate's end must lie in the past",
           nonNegative())
      .add("gesture_end_still", &s.end_still_s, "s of stillness after it that ends it",
           nonNegative())
      .add("gesture_end_palm_travel", &s.end_palm_travel_m,
           "m the palm travels after it that ends it", nonNegative())
      .add("gesture_end_stop_speed", &s.end_stop_speed, "m/s every part stays under in a stop",
           nonNegative())
      .add("gesture_end_stop", &s.end_stop_s, "s under it that make a stop", nonNegative())
      .add("gesture_end_stop_lead", &s.end_stop_lead_s,
           "s before a candidate's end a stop may begin", nonNegative())
      .add("gesture_end_onset_speed", &s.end_onset_speed,
           "m/s a part reaches after a stop: a new movement", nonNegative())
      .add("gesture_end_onset", &s.end_onset_s, "s after the stop it must reach it within",
           nonNegative())
      .add("gesture_end_complete_ratio", &s.end_complete_ratio,
           "whole-template over best-prefix cost a whole gesture has; <= 0: off")
      .add("gesture_end_stop_confirm", &s.end_stop_confirm_s,
           "s a candidate ended by a stop must stay unbeaten", nonNegative())
      .add("gesture_end_stop_reach", &s.end_stop_reach_s,
           "s past the stop later windows may end and still compete", nonNegative())
      .add("gesture_end_travel_return_ratio", &s.end_travel_return_ratio,
           "share of its farthest a partial candidate's end lies from its start beyond which "
           "gesture_end_palm_travel_away applies; <= 0: off")
      .add("gesture_end_quiet_return_ratio", &s.end_quiet_return_ratio,
           "largest return ratio of a whole candidate a quiet stop ends", nonNegative())
      .add("gesture_end_quiet_stop", &s.end_quiet_stop_s,
           "s of a stop after a whole, returned candidate that end it; <= 0: off")
      .add("gesture_end_palm_travel_away", &s.end_palm_travel_away_m,
           "m the palm travels after such a candidate that ends it", nonNegative())
      // Static/dynamic arbitration by motion (pipeline/recognition_arbiter.h).
      .add("posture_hold", &arbiter.hold_s, "s still before a posture counts", nonNegative())
      .add("hold_wobble_max", &arbiter.wobble_max_s, "s of drift a hold rides out", nonNegative())
      .add("hold_rigid_drift_max", &arbiter.rigid_drift_max_s,
           "s of the whole hand drifting (its shape still) a hold rides out", nonNegative())
      .add("hold_dropout_max", &arbiter.dropout_max_s, "s without a hand a hold rides out",
           nonNegative())
      .add("hold_drift_break_max", &arbiter.drift_break_max_s,
           "s a hold broken by drift only may restart", nonNegative())
      .add("onset_frames", &arbiter.onset_frames, "frames over which a rising speed is seen",
           atLeast(1))
      .add("onset_monotony", &arbiter.onset_monotony, "share of those steps that rise",
           inRange(0.0, 1.0))
      .add("onset_rise", &arbiter.onset_rise, "m/s the speed rises by in all", nonNegative())
      .add("onset_speed", &arbiter.onset_speed, "m/s the speed rises to", nonNegative())
      .add("onset_trend_rise", &arbiter.trend_rise,
           "m/s a fingertip's speed rose in a hold that then waits for its onset", nonNegative())
      .add("onset_trend_wait", &arbiter.trend_wait_s, "s past posture_hold such a hold waits",
           nonNegative())
      .add("onset_trend_fall_max", &arbiter.trend_fall_max,
           "m/s a rise may fall back and still be a movement starting", nonNegative())
      .add("gesture_motion", &arbiter.gesture_motion_s, "s of movement before a gesture's hold",
           nonNegative())
      .add("gesture_palm_travel", &arbiter.gesture_palm_travel_m,
           "m the palm stays within in that movement", nonNegative())
      .add("gesture_shape_lead", &arbiter.gesture_shape_lead_s,
           "s the shape changed before the palm moved in a re-placed gesture (0: off)",
           nonNegative())
      .add("gesture_shape_dip", &arbiter.shape_dip_s,
           "s with every fingertip still relative to the palm that ends a shape change",
           nonNegative())
      .add("gesture_replace_travel", &arbiter.gesture_replace_travel_m,
           "m the palm moved at most in a re-placed gesture", nonNegative())
      .add("posture_cautious_labels", &arbiter.cautious_labels,
           "comma-separated postures that begin gestures: full look-ahead, smooth-rise check")
      .add("posture_cautious_wait", &arbiter.cautious_wait_s,
           "s past posture_hold such a posture waits", nonNegative())
      .add("rise_fit_frames", &arbiter.rise_fit_frames,
           "frames of a fingertip's speed fitted with a line", atLeast(3))
      .add("rise_fit_slope", &arbiter.rise_fit_slope, "m/s per s the fitted line rises at least",
           nonNegative())
      .add("rise_fit_max_slope", &arbiter.rise_fit_max_slope,
           "m/s per s the line rises at most (steeper: jitter or a blip)", nonNegative())
      .add("rise_fit_r2", &arbiter.rise_fit_r2, "share of the speed's variance the line explains",
           inRange(0.0, 1.0))
      .add("rise_fit_speed", &arbiter.rise_fit_speed,
           "m/s the speed's newest frames reach at least", nonNegative())
      .add("steady_frames", &arbiter.steady_frames,
           "frames over which a fingertip's mean velocity against the palm is taken", atLeast(2))
      .add("steady_speed", &arbiter.steady_speed,
           "m/s that mean reaches when a cautious posture's fingertip moves one way (0: off)",
           nonNegative())
      .add("steady_wait", &arbiter.steady_wait_s,
           "s more such a posture waits before it is dropped (else it goes out)", nonNegative())
      .add("motion_break", &arbiter.motion_break_s, "s still that ends a movement", nonNegative())
      .add("transition_shape_lead", &arbiter.transition_shape_lead_s,
           "s within which the palm joins a short shape change: a transition, not a gesture",
           nonNegative())
      .add("hold_reshape_speed", &arbiter.reshape_speed,
           "m/s against the palm two fingertips reach when the handshape changes", nonNegative())
      .add("signing_space_max_distance", &arbiter.max_palm_distance_m,
           "m from the device beyond which a hold is no posture", positive())
      .add("signing_space_max_angle", &arbiter.max_palm_angle_rad,
           "rad off the device's axis beyond which a hold is no posture", positive())
      .add("gesture_cover_slack", &arbiter.slack_s,
           "s around a reported gesture within which postures are superseded", nonNegative())
      .add("source_done_topic", &source_done_topic, "latched end-of-recording topic")
      .add("silence_timeout", &silence_timeout,
           "s without a frame after which what waits is published (<= 0: off)")
      // The spotter's own cross-checks (GestureSpotter's constructor), by parameter name.
      .addRule([&s]() -> std::string {
        if (s.min_duration_s < 2.0 * s.sample_period_s)
          return "~gesture_min_duration must be at least two ~gesture_sample_period";
        if (s.max_duration_s < s.min_duration_s)
          return "~gesture_max_duration must be >= ~gesture_min_duration";
        return "";
      });
  return t;
}

void ClassifierNodeConfig::deriveShared() {
  recogniser.order.max_id_back = stream_max_id_back;
  spotter.validation = recogniser.validation;
  spotter.order = recogniser.order;
  spotter.moving_speed = recogniser.gate.max_speed;  // one threshold routes both ways
  // The arbiter sees motion as the recogniser does.
  arbiter.validation = recogniser.validation;
  arbiter.gate = recogniser.gate;
  arbiter.wobble_speed = recogniser.rearm_speed;  // the drift / transition line
  arbiter.absence_break_s = recogniser.debounce.rearm_after_absence_s;
  arbiter.fast_break_s = recogniser.debounce.rearm_after_s;
  arbiter.min_moving_parts = recogniser.rearm_moving_parts;
  arbiter.blip_rise_s = recogniser.blip_rise_s;
  arbiter.blip_max_s = recogniser.blip_ride_out_s;
}

}  // namespace sign_hand
