#!/usr/bin/env bash
# Trains the shipped static-posture models on the simulated training sets (HRI: with the
# real-recording effects, see train_set below) and evaluates them on
# the unseen-subject test sets (datasets/README.md), as thesis 4.4.3 / 4.6. In config/models/:
#   hri.model           all 19 HRI classes: 0-9 A B C F I L U X Y
#   rri.model           all 16 RRI classes: 0-9 A C I L X Y
#   <mode>_digits.model, <mode>_letters.model   one subset each, as the thesis' tables
#   <mode>_all.model    links to <mode>.model    (the launch files' config/models/<mode>_<set>.model)
#   gestures.model      the ten dynamic gestures (ND-DTW), for classifier_node's spotter
# and reports the digits-only and letters-only figures of thesis Tables 4.5, 4.9, 4.13, 4.15
# two ways: the separate subset model, and the full model scored on the subset's test samples.
# Logs (pre-processing drops, per-class tables, confusion matrices) go to config/models/*.log.
#
#   scripts/train_models.sh [--block N] [--rejection calibrated|thesis] [--target-frr F]
#       (defaults: blocks of 0.08 s, 10 frames at 120 fps, and the rejection threshold
#       calibrated on held-out training subjects at a 2 % false-reject rate: see
#       posture_dataset.h and eval/frr_calibration.h; --block N counts N frames instead)
#
# Generates the datasets first (scripts/generate_datasets.sh) if they are missing; builds the
# workspace if `train` is missing.
source "$(dirname "${BASH_SOURCE[0]}")/common.sh"

block_args=()
rejection_args=()
block_text="0.08 s"
while [ $# -gt 0 ]; do
  case "$1" in
    --block) block_args=(--block "$2"); block_text="$2 frames"; shift 2 ;;
    --rejection|--target-frr) rejection_args+=("$1" "$2"); shift 2 ;;
    -h|--help) sed -n '2,15p' "${BASH_SOURCE[0]}" | sed 's/^# \{0,1\}//'; exit 0 ;;
    *) echo "train_models.sh: unknown argument '$1' (try --help)" >&2; exit 2 ;;
  esac
done

sign_hand_tools_env train
TRAIN="$SIGN_HAND_WS/devel/lib/sign_hand/train"

# Relative paths, so the logs and the models' provenance do not name this checkout.
cd "$SIGN_HAND_ROOT"
DATA=datasets/generated
MODELS=config/models
sign_hand_require_datasets hri_styled_train hri_test rri_train rri_test
mkdir -p "$MODELS"

DIGITS=0,1,2,3,4,5,6,7,8,9
HRI_LETTERS=A,B,C,F,I,L,U,X,Y
RRI_LETTERS=A,C,I,L,X,Y

# value KEY LOG: the number after "KEY: " on the log's last such line.
value() { sed -n "s/^$1: *//p" "$2" | tail -n 1; }
subset_value() { sed -n "s/^subset_accuracy_percent $1: *//p" "$2" | tail -n 1; }

# The training set per mode. HRI: the plain signers with the real-recording effects a live
# stream has (generate_datasets.sh, docs/simulator.md), because people are not the plain
# simulator: trained on plain signers, the digits model met real-like new signers at 81 % with
# 9 % rejected (letters 85 %), trained on these at 95 % with 0.5 % (letters 99 %):
# `bench_enrol --labels 0,...,9 --signers 10 --seconds 0 --effects all --base-effects
# hand_type_flips,occlusion_guesses,posture_styles,orientation_habits`. Without the
# orientation habits the styled base reached only 81-87 %. The robot hand has no signer's
# habits: RRI trains on its plain sessions. Both test on the plain unseen sets, as the thesis'
# tables.
train_set() { if [ "$1" = hri ]; then echo hri_styled_train; else echo "$1_train"; fi; }

# train_one MODE NAME CLASSES OUT LOG [extra train args...]
train_one() {
  local mode="$1" name="$2" classes="$3" out="$4" log="$5"
  shift 5
  sign_hand_log "training $mode $name ($classes) on $(train_set "$mode") -> $out"
  "$TRAIN" --train "$DATA/$(train_set "$mode").csv" --test "$DATA/${mode}_test.csv" --out "$out" \
    --classes "$classes" "${block_args[@]}" "${rejection_args[@]}" "$@" > "$log"
}

results=()
for mode in hri rri; do
  if [ "$mode" = hri ]; then letters="$HRI_LETTERS"; else letters="$RRI_LETTERS"; fi
  log="$MODELS/$mode.log"
  train_one "$mode" all "$DIGITS,$letters" "$MODELS/$mode.model" "$log" \
    --subset "digits=$DIGITS" --subset "letters=$letters"
  ln -sfn "$mode.model" "$MODELS/${mode}_all.model"
  results+=("$mode all classes ($mode.model): $(value accuracy_percent "$log") % of $(value n_test "$log"), rejected $(value rejected "$log"), among accepted $(value accepted_accuracy_percent "$log") %")
  results+=("$mode digits, scored on the full model: $(subset_value digits "$log") %")
  results+=("$mode letters, scored on the full model: $(subset_value letters "$log") %")
  for subset in digits letters; do
    if [ "$subset" = digits ]; then classes="$DIGITS"; else classes="$letters"; fi
    slog="$MODELS/${mode}_$subset.log"
    train_one "$mode" "$subset" "$classes" "$MODELS/${mode}_$subset.model" "$slog"
    results+=("$mode $subset, separate model (${mode}_$subset.model): $(value accuracy_percent "$slog") % of $(value n_test "$slog"), rejected $(value rejected "$slog")")
  done
done

sign_hand_log "results (unseen test subjects; rejected samples count as wrong; blocks of $block_text)"
for r in "${results[@]}"; do echo "  $r"; done
echo "  thesis SVM (Tables 4.5, 4.9, 4.13, 4.15): HRI digits 98.25 %, HRI letters 98.44 %, RRI digits 100 %, RRI letters 99.83 %"

# The dynamic gestures (thesis 5.4.2): ND-DTW keeping every training sample as a template, each
# class's rejection coefficient calibrated for live spotting on the training signers' own mixed
# sessions, each signer held out of the model that spots them (README, "Dynamic gestures";
# eval/spotting_calibration.h), tested on the unseen s10-s19 (Table 5.2's layout in the log).
GTRAIN="$SIGN_HAND_WS/devel/lib/sign_hand/train_gestures"
sign_hand_log "training the gesture model -> $MODELS/gestures.model"
"$GTRAIN" --train "$DATA/gestures_train.csv" --test "$DATA/gestures_test.csv" --classifier dtw --templates all \
  --spotting-sessions 6 --subject-seed 1 --out "$MODELS/gestures.model" > "$MODELS/gestures.log"
echo "  gestures (gestures.model, ND-DTW): $(value accuracy_percent "$MODELS/gestures.log") % of $(value n_test "$MODELS/gestures.log"), rejected $(value rejected "$MODELS/gestures.log"); thesis Table 5.2: ND-DTW 95 %, DHMM 97 %"
