#!/usr/bin/env bash
# Regenerates every thesis table (Tables 4.5-4.16, 5.2-5.4) on the simulated data with
# `evaluate` (tools/evaluate.cpp), and writes docs/results.md (the project's figures beside
# the thesis', how to rerun) and docs/figures/*.png:
#   - static postures, HRI and RRI, digits and letters: SVM, k-NN, ANBC (hold-out: trained on
#     the training subjects, tested on unseen subjects, as datasets/README.md)
#   - dynamic gestures: ND-DTW and DHMM (hold-out)
#   - each posture feature set's leave-subjects-out accuracy (HRI, SVM; training and test
#     subjects pooled, 5 subject groups)
#   - the parameter search (SVM C and kernel, k-NN k; DTW radius/smoothing/normalisation,
#     HMM states/symbols), on the training subjects only
#   - rejection calibration: HRI digits with the letters as unknown postures, gestures with
#     two gestures held out as unknown
#
#   scripts/regenerate_tables.sh [--quick]     (--quick: skip the search and calibration)
#
# Builds the workspace if `evaluate` is missing and generates the datasets if they are
# missing (scripts/generate_datasets.sh). Takes several minutes (the HRI frame files are
# 0.5 GB to read per run). Not run in CI.
source "$(dirname "${BASH_SOURCE[0]}")/common.sh"

quick=0
for arg in "$@"; do
  case "$arg" in
    --quick) quick=1 ;;
    -h|--help) sed -n '2,19p' "${BASH_SOURCE[0]}" | sed 's/^# \{0,1\}//'; exit 0 ;;
    *) echo "regenerate_tables.sh: unknown argument '$arg' (try --help)" >&2; exit 2 ;;
  esac
done

sign_hand_tools_env evaluate
EVALUATE="$SIGN_HAND_WS/devel/lib/sign_hand/evaluate"

# Relative paths, so the page does not name this checkout.
cd "$SIGN_HAND_ROOT"
DATA=datasets/generated
sign_hand_require_datasets hri_train hri_test rri_train rri_test gestures_train gestures_test \
  air_writing_train.grt air_writing_test.grt skeleton_gestures_train.grt skeleton_gestures_test.grt

FIGURES=docs/figures
PAGE=docs/results.md
WORK=$(mktemp -d "${TMPDIR:-/tmp}/sign_hand_tables.XXXXXX")
trap 'rm -rf "$WORK"' EXIT
SUMMARY="$WORK/summary.tsv"
mkdir -p "$FIGURES"
rm -f "$FIGURES"/*.png
sections=()
started=$(date +%s)

# run [--no-figures] NAME [evaluate args...]: one experiment; its section goes to
# $WORK/NAME.md, its log to $WORK/NAME.log (kept on failure), its figures (unless
# --no-figures: the cross-validation runs, whose matrices repeat the hold-out ones) to
# docs/figures.
run() {
  local figures=(--figures "$FIGURES")
  if [ "$1" = --no-figures ]; then
    figures=()
    shift
  fi
  local name="$1"
  shift
  sign_hand_log "$name: evaluate $*"
  if ! "$EVALUATE" --name "$name" --report "$WORK/$name.md" "${figures[@]}" \
      --summary "$SUMMARY" "$@" > "$WORK/$name.log" 2>&1; then
    tail -n 30 "$WORK/$name.log"
    cp "$WORK/$name.log" "${TMPDIR:-/tmp}/sign_hand_$name.log"
    sign_hand_log "$name failed (log: ${TMPDIR:-/tmp}/sign_hand_$name.log)"
    exit 1
  fi
  # The report links figures relative to itself; the page lives in docs/.
  sed -i "s#(\.\./\.\./[^)]*/docs/figures/#(figures/#g; s#([^)]*docs/figures/#(figures/#g" "$WORK/$name.md"
  sections+=("$name")
  grep -E "^(accuracy_percent|classifier):" "$WORK/$name.log" | paste -sd' ' | sed 's/^/    /'
}

# k-NN and ANBC as GRT runs them: no posterior threshold (GRT has none for them; the
# thesis' 0.8 is its SVM setting); ANBC keeps GRT's null rejection (gamma 10).
STATIC=(--classifier svm,knn,anbc --params knn:reject=0 --params anbc:reject=0)
run hri_digits  --train $DATA/hri_train.csv --test $DATA/hri_test.csv --set digits  "${STATIC[@]}"
run hri_letters --train $DATA/hri_train.csv --test $DATA/hri_test.csv --set letters "${STATIC[@]}"
run rri_digits  --train $DATA/rri_train.csv --test $DATA/rri_test.csv --set digits  "${STATIC[@]}"
run rri_letters --train $DATA/rri_train.csv --test $DATA/rri_test.csv --set letters "${STATIC[@]}"
run gestures    --train $DATA/gestures_train.csv --test $DATA/gestures_test.csv --classifier dtw,hmm
# Data from elsewhere, as issue 10 ran it: a GRT file of fingertip trajectories and nothing
# else (no subjects, no feature, no options): what `evaluate` picks by itself.
run --no-figures air_writing --train $DATA/air_writing_train.grt --test $DATA/air_writing_test.grt \
  --classifier dtw --thesis none --passes 1
run --no-figures skeleton_gestures --train $DATA/skeleton_gestures_train.grt \
  --test $DATA/skeleton_gestures_test.grt --classifier dtw --thesis none --passes 1

for feature in thesis_distances_9d scaled_distances_9d flexion_angles_20d sightline_pose_35d; do
  for set in digits letters; do
    run --no-figures "loso_${feature}_hri_$set" --train $DATA/hri_train.csv,$DATA/hri_test.csv --set "$set" \
      --feature "$feature" "${STATIC[@]}" --protocol loso --folds 5 --thesis none --passes 1
  done
done

if [ "$quick" -eq 0 ]; then
  run --no-figures search_hri_digits --train $DATA/hri_train.csv --test $DATA/hri_test.csv \
    --set digits --classifier svm,knn --params knn:reject=0 --search --search-folds 5 --passes 1
  run --no-figures search_gestures --train $DATA/gestures_train.csv --test $DATA/gestures_test.csv \
    --classifier dtw,hmm --search --search-folds 5 --passes 1
  run calibrate_hri_digits --train $DATA/hri_train.csv --test $DATA/hri_test.csv --set digits \
    "${STATIC[@]}" --calibrate --passes 1
  run calibrate_gestures --train $DATA/gestures_train.csv --test $DATA/gestures_test.csv \
    --classifier dtw,hmm --calibrate --unknown good,love --passes 1
fi

# Live: postures and gestures together on mixed sessions of unseen signers (the static chain,
# the spotter and the arbiter exactly as classifier_node runs them, with its shipped parameters;
# tools/score_sessions). Groups of 10 signers, each with its own session seed, in three roles:
# the tuning group (defaults were chosen on it and on other tuning groups), the five groups of
# record (only ever run to report, never to choose a default) and the late check (s100-s119,
# kept back until the session-9 check: run once defaults were frozen).
LIVE_GROUPS=(
  "20-29 400 tuning"
  "10-19 300 record" "30-39 500 record" "40-49 600 record" "80-89 1000 record" "90-99 1100 record"
  "100-109 1600 late" "110-119 1700 late"
)
live() {
  local common=(--model config/models/hri_digits.model --labels 0,1,2,3,4,5,6,7,8,9 --repeats 3
                --gesture-model config/models/gestures.model)
  local group subjects seed role log
  for group in "${LIVE_GROUPS[@]}"; do
    read -r subjects seed role <<< "$group"
    log="$WORK/live_mixed_${subjects}_$seed.log"
    sign_hand_log "live_mixed ($role): score_sessions --subjects $subjects --seed $seed"
    "$SIGN_HAND_WS/devel/lib/sign_hand/score_sessions" "${common[@]}" --subjects "$subjects" \
        --seed "$seed" > "$log" 2>&1 || {
      tail -n 30 "$log"
      exit 1
    }
  done
  # v LOG KEY [FIELD]: the value of "KEY: ..." in LOG (FIELD: the word after it, e.g. p99).
  v() {
    if [ -n "${3:-}" ]; then
      sed -n "s/^$2: .*\b$3 \([^ ]*\).*/\1/p" "$1"
    else
      sed -n "s/^$2: //p" "$1"
    fi
  }
  {
    echo "## live_mixed (issue 11: postures and gestures together, live)"
    echo
    echo "\`score_sessions ${common[*]} --subjects A-B --seed S\`"
    echo "for each group below: 10 unseen signers each, signing the ten digits, the ten gestures and"
    echo "two pauses or meaningless movements three times in random order, through classifier_node's"
    echo "chain with config/classifier.yaml's defaults; latencies in simulated time, from the stamps"
    echo "of the frames involved. Roles: *tuning*, defaults were chosen on it (and on other tuning"
    echo "groups); *record*, only ever run to report; *late*, kept back and first run after the"
    echo "defaults were frozen. Posture latency counts from the first still frame after the"
    echo "movement; gesture latency from the gesture's last frame. Targets (issue 11): spurious"
    echo "<= 1 per 100 postures, posture p99 <= 300 ms, gesture precision and recall >= 98 %, gesture"
    echo "p99 <= 500 ms."
    echo
    echo "| signers / seed | role | postures | accuracy | spurious (per 100) | posture latency median / p99 | gestures | precision / recall | gesture latency median / p99 | spotter µs per frame, p99 |"
    echo "|---|---|--:|--:|--:|--:|--:|--:|--:|--:|"
    for group in "${LIVE_GROUPS[@]}"; do
      read -r subjects seed role <<< "$group"
      log="$WORK/live_mixed_${subjects}_$seed.log"
      echo "| s$subjects / $seed | $role | $(v "$log" postures) | $(v "$log" accuracy_percent) %" \
        "| $(v "$log" spurious) ($(v "$log" spurious_per_100_postures))" \
        "| $(v "$log" posture_latency_from_hold_start_ms median) / $(v "$log" posture_latency_from_hold_start_ms p99) ms" \
        "| $(v "$log" gestures) | $(v "$log" spotting_precision_percent) / $(v "$log" spotting_recall_percent) %" \
        "| $(v "$log" gesture_latency_from_last_frame_ms median) / $(v "$log" gesture_latency_from_last_frame_ms p99) ms" \
        "| $(v "$log" spotter_us_per_frame_p99) |"
    done
    echo
    echo "What the arbiter dropped (each group's answers that never reached the robot, by reason):"
    echo
    echo "| signers / seed | transitional | a gesture's handshape | outside the signing space | after a one-part movement | superseded by a gesture |"
    echo "|---|--:|--:|--:|--:|--:|"
    for group in "${LIVE_GROUPS[@]}"; do
      read -r subjects seed role <<< "$group"
      log="$WORK/live_mixed_${subjects}_$seed.log"
      echo "| s$subjects / $seed | $(v "$log" postures_dropped_transitional) | $(v "$log" postures_dropped_in_gesture_motion)" \
        "| $(v "$log" postures_dropped_outside_signing_space) | $(v "$log" postures_dropped_after_one_part_movement)" \
        "| $(v "$log" postures_superseded_by_gestures) |"
    done
    echo
    echo "\`score_sessions --verbose\` lists, under each missed or late answer, the arbiter's drops"
    echo "and the spotter's reports with the rule that ended them. The demo's mixed run reports the"
    echo "same figures through the ROS graph (scripts/demo.sh)."
    echo
  } > "$WORK/live_mixed.md"
  sections+=(live_mixed)
}
live

# ---- the page
elapsed=$(( $(date +%s) - started ))
{
  echo "# Results: the thesis' experiments on the simulated data"
  echo
  echo "Generated by \`scripts/regenerate_tables.sh\` (${elapsed} s on $(nproc) cores); do not edit by"
  echo "hand. The thesis' figures are transcribed in \`eval/src/thesis_results.cpp\` (with the"
  echo "table each comes from). Data: \`datasets/generated/\` (\`scripts/generate_datasets.sh\`;"
  echo "simulated signers s00-s09 train, s10-s19 test, never the same hand; robot sessions"
  echo "robot00-09 train, robot10-14 test). Accuracy counts rejected samples as wrong, as the"
  echo "thesis' tables do."
  echo
  echo "Classifiers as the thesis ran them: the SVM as 4.4.3 (linear C-SVC, C = 1, [-1, 1]"
  echo "scaling, rejected below probability 0.8); k-NN and ANBC with GRT's defaults (k = 10;"
  echo "ANBC null rejection gamma 10; no posterior threshold, which GRT does not have for them);"
  echo "ND-DTW and DHMM with the parameters of 5.6. The thesis' confusion matrices survive in its"
  echo "text only as each row's values, so beside ours the page lists the thesis' off-diagonal"
  echo "values per row (with the class it names in its discussion)."
  echo
  echo "The parameter search scores each grid point by cross-validation over the *training*"
  echo "subjects only (5 subject groups); the rejection calibration fits on two thirds of the"
  echo "training subjects, sweeps the threshold on the other third with postures or gestures the"
  echo "model never saw as unknowns (letters for a digit model; two held-out gestures), and then"
  echo "reports false-accept and false-reject rates on the test subjects at the chosen point."
  echo
  echo "## Rerun"
  echo
  echo '```bash'
  echo 'scripts/regenerate_tables.sh            # everything (builds and generates data if needed)'
  echo 'scripts/regenerate_tables.sh --quick    # without the parameter search and calibration'
  echo '# one experiment, e.g. thesis Table 4.5 (HRI digits, SVM / k-NN / ANBC):'
  echo 'rosrun sign_hand evaluate --train datasets/generated/hri_train.csv \'
  echo '    --test datasets/generated/hri_test.csv --set digits --classifier svm,knn,anbc'
  echo '```'
  echo
  echo "## Summary"
  echo
  echo "| experiment | classifier | protocol | feature | test samples | accuracy % | µs / sample | rejected | thesis | thesis % | thesis µs / sample |"
  echo "|---|---|---|---|--:|--:|--:|--:|---|--:|--:|"
  awk -F'\t' '{ printf "| %s | %s | %s | `%s` | %s | %s | %s | %s | %s | %s | %s |\n", $1, $2, $3, $4, $5, $6, $7, $8, $9, $10, $11 }' "$SUMMARY"
  echo
  echo "Thesis times are its per-class batch times (ms per 200 postures or 20 gestures) per"
  echo "sample, on its 2018 PC through GRT; ours are the fastest of repeated batch passes on this"
  echo "machine, so only the ratios between classifiers compare."
  echo
  echo "## Feature sets, leave-subjects-out (HRI, 20 signers in 5 groups)"
  echo
  echo "| feature | set | SVM % | k-NN % | ANBC % |"
  echo "|---|---|--:|--:|--:|"
  awk -F'\t' '$1 ~ /^loso_/ { split($1, p, "_hri_"); f = substr(p[1], 6); key = f "\t" p[2];
      if (!(key in seen)) { order[++n] = key; seen[key] = 1 } acc[key, $2] = $6 }
    END { for (i = 1; i <= n; i++) { split(order[i], k, "\t");
      printf "| `%s` | %s | %s | %s | %s |\n", k[1], k[2], acc[order[i], "svm"], acc[order[i], "knn"],
        acc[order[i], "anbc"] } }' "$SUMMARY"
  echo
  for s in "${sections[@]}"; do
    cat "$WORK/$s.md"
  done
} > "$PAGE"
sign_hand_log "wrote $PAGE and $(ls "$FIGURES"/*.png | wc -l) figures in $FIGURES (${elapsed} s)"
