// Everything that makes simulated Leap data imperfect, with the defaults the datasets use.
// Thesis 3.3.2 names the device's faults (communication interruptions, meaningless finger data
// when fingers overlap, a compressed working area) and 4.2 the distal-phalanx jitter that its
// 10 mm/s velocity gate and averaging remove. The defaults are set so that a held posture is
// below the gate most of the time but not always, and a few percent of frames are wrong in
// ways the pre-processing does not catch.
#pragma once

namespace sign_hand::sim {

struct TrackingParams {
  // Master switch: false gives perfect tracking (every frame valid, no noise, no faults, the
  // hand perfectly still) - for tests and for looking at the posture library itself.
  bool enabled = true;

  double fps = 120.0;  // the device's frame rate (frames are stamped 1/fps apart)

  // --- Sensor noise on every joint, device frame --------------------------------------
  // Temporally correlated (the SDK fits a hand model, it does not report raw points), standard
  // deviation per axis at the reference distance on the device axis; it grows as
  // (distance / reference)^distance_exponent x (1 + off_axis_gain (angle / 45 deg)^2).
  double position_sd_m = 0.0012;
  double position_noise_tau_s = 0.60;  // correlation time
  double white_noise_sd_m = 0.00002;   // frame-to-frame, uncorrelated
  double reference_distance_m = 0.35;
  double distance_exponent = 2.0;
  double off_axis_gain = 0.6;
  // Shares of the noise: the whole hand moves together, each finger as a unit, each joint.
  double hand_noise_share = 0.8;
  double finger_noise_share = 0.6;
  double joint_noise_share = 0.3;

  // --- The signer's own motion while "holding still" ------------------------------------
  double drift_sd_m = 0.0020;  // slow wander of the palm
  double drift_tau_s = 2.0;
  double drift_rotation_sd_rad = 0.010;
  double tremor_amplitude_m = 0.00005;  // physiological tremor
  double tremor_frequency_hz = 9.0;
  // Now and then the signer re-positions the hand: a quick shift that breaks the velocity gate.
  double adjustment_rate_hz = 0.10;
  double adjustment_size_m = 0.006;
  double adjustment_duration_s = 0.35;

  // --- Distal-phalanx jitter (thesis 4.2): bursts of fingertip vibration -----------------
  double jitter_rate_hz = 0.12;  // per finger
  double jitter_duration_min_s = 0.08;
  double jitter_duration_max_s = 0.35;
  double jitter_amplitude_m = 0.0018;
  double jitter_frequency_hz = 7.0;

  // --- Dropouts (thesis 3.3.2: interruptions, mostly at the start or end of a recording) --
  double dropout_rate_hz = 0.03;  // starts of a run inside a recording
  double dropout_mean_frames = 10.0;
  double edge_dropout_probability = 0.30;  // each of the recording's start and end
  double edge_window_s = 0.4;              // an edge run starts within this of the edge
  double edge_dropout_mean_frames = 14.0;

  // --- Self-occlusion (thesis 3.3.2 "meaningless frames", 4.2) ---------------------------
  // A curled finger hidden behind others is, from time to time, reported at its neighbour's
  // place (swap) or snapped to the SDK's idea of it (a curled finger reported extended).
  // Rate per finger = occlusion_rate_hz x curl x (occlusion_base + roll_gain |sin roll|);
  // more when the wrist is rotated and the fingers overlap in the camera's view.
  double occlusion_rate_hz = 0.06;
  double occlusion_base = 0.35;
  double occlusion_roll_gain = 1.2;
  double extended_snap_rate_hz = 0.01;  // an extended finger snapped curled (per finger)
  double occlusion_duration_min_s = 0.15;
  double occlusion_duration_max_s = 0.9;
  double swap_probability = 0.5;  // swap rather than snap
  double fault_ramp_s = 0.05;     // how fast the SDK's model jumps to the wrong finger

  // --- Real-recording effects (issue 10 item 6), off by default --------------------------
  // Each is switched on by its own flag and draws from its own random stream (derived from
  // the seed and the subject), so switching one on leaves every other number of a dataset as
  // it was, and the plain datasets stay byte for byte what they were. Where each magnitude
  // comes from: docs/simulator.md.
  //
  // Hand-type flips: the Leap's left/right decision flips for a run of frames inside a
  // recording (issue 10: seen in the real static set). Assumption for the geometry: the SDK
  // fits the other hand's model to the same image, so the joints stay where they were and the
  // palm normal turns over (a right hand palm down and a left hand palm up have the same
  // outline seen from below). Rate and run length: assumptions (a few frames, in roughly one
  // recording in four of the issue's ~1 s recordings).
  bool hand_type_flips = false;
  double flip_rate_hz = 0.3;  // run starts per second of tracked hand
  double flip_duration_min_s = 0.03;
  double flip_duration_max_s = 0.30;

  // Occlusion guesses: a finger hidden behind others or behind the palm for a stretch is still
  // reported with all four bones (LeapC's LEAP_DIGIT always carries bones[4], no visibility
  // flag, and LEAP_HAND::confidence is not used: reference/leap-and-hardware.md), but where
  // the SDK's hand model guesses it: pulled toward a relaxed finger plus an error that holds
  // for the stretch. Finite, never NaN. Rates, durations and the guess: assumptions.
  // Rate per finger = occlusion_guess_rate_hz x (base + curl + roll_gain |sin roll|).
  bool occlusion_guesses = false;
  double occlusion_guess_rate_hz = 0.08;
  double occlusion_guess_base = 0.3;
  double occlusion_guess_roll_gain = 1.0;
  double occlusion_guess_duration_min_s = 0.3;  // "for stretches"
  double occlusion_guess_duration_max_s = 1.5;
  double occlusion_guess_weight = 0.7;         // how far the report moves to the guess, 0..1
  double occlusion_guess_error_sd_rad = 0.15;  // per joint, held for the stretch
  double occlusion_guess_ramp_s = 0.1;

  // --- What the SDK derives ------------------------------------------------------------
  double velocity_smoothing_s = 0.06;   // the SDK's velocity filter (exponential)
  double extended_max_bend_deg = 60.0;  // a finger is "extended" below this total bend
  double confidence_noise_sd = 0.02;
};

}  // namespace sign_hand::sim
