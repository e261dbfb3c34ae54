#!/usr/bin/env bash
# What each real-recording effect (issue 10 item 6, docs/simulator.md) costs the shipped
# defaults: `evaluate --protocol loso` without --params, rejection counted as wrong, on the
# plain HRI sets, on the plain sets with one effect on at a time, and on the real-like sets
# (all effects: datasets/generated/hri_reallike_*.csv). Prints one table row per set and
# variant: accuracy, false-reject rate (rejected / samples), the share accepted with the wrong
# label, and samples.
#
#   scripts/measure_real_effects.sh [--set digits|letters] [--variants V,V,..] [--features F,F,..]
#
# Variants: plain hand_type_flips short_recordings occlusion_guesses posture_styles
# orientation_habits all, and
# any of them but plain as V_xK (e.g. all_x2, posture_styles_x2: strengths times K,
# `simulate --effects-scale K`; not run unless named). --features: posture features to run
# each set with (`evaluate --feature F`); default: the tools' default only.
# Datasets that are missing are made first (the plain and real-like ones by
# scripts/generate_datasets.sh, the one-effect ones here, into datasets/generated/effects/).
# Takes several minutes per variant (the plain-length sets are large).
source "$(dirname "${BASH_SOURCE[0]}")/common.sh"

sets="digits letters"
variants="plain hand_type_flips short_recordings occlusion_guesses posture_styles orientation_habits all"
features=""
while [ $# -gt 0 ]; do
  case "$1" in
    --set) sets="$2"; shift 2 ;;
    --variants) variants="${2//,/ }"; shift 2 ;;
    --features) features="${2//,/ }"; shift 2 ;;
    -h|--help) sed -n '2,18p' "${BASH_SOURCE[0]}" | sed 's/^# \{0,1\}//'; exit 0 ;;
    *) echo "measure_real_effects.sh: unknown argument '$1' (try --help)" >&2; exit 2 ;;
  esac
done

sign_hand_tools_env simulate evaluate
BIN="$SIGN_HAND_WS/devel/lib/sign_hand"
OUT="$SIGN_HAND_ROOT/datasets/generated"
EFFECTS="$OUT/effects"
mkdir -p "$EFFECTS"
sign_hand_require_datasets hri_train hri_test hri_reallike_train hri_reallike_test

files_for() {  # variant -> "train test"
  case "$1" in
    plain) echo "$OUT/hri_train.csv $OUT/hri_test.csv" ;;
    all) echo "$OUT/hri_reallike_train.csv $OUT/hri_reallike_test.csv" ;;
    all_x*) echo "$EFFECTS/hri_reallike_${1#all_}_train.csv $EFFECTS/hri_reallike_${1#all_}_test.csv" ;;
    *) echo "$EFFECTS/hri_$1_train.csv $EFFECTS/hri_$1_test.csv" ;;
  esac
}

for v in $variants; do
  effects="${v%_x*}"  # EFFECT_xK: EFFECT at K times its strength
  scale=""
  [ "$effects" != "$v" ] && scale="--effects-scale ${v##*_x}"
  case "$v" in
    plain|all) continue ;;
  esac
  case "$effects" in
    hand_type_flips|occlusion_guesses|posture_styles|orientation_habits) train_args="--frames-per-position 240 $scale"; test_args="--frames-per-position 120 $scale" ;;
    short_recordings|all) train_args="--recordings 8 $scale"; test_args="--recordings 4 $scale" ;;
    *) echo "measure_real_effects.sh: unknown variant '$v'" >&2; exit 2 ;;
  esac
  read -r train test <<< "$(files_for "$v")"
  # The plain sets' subjects and seed, with the one effect on.
  # shellcheck disable=SC2086
  [ -f "$train" ] || "$BIN/simulate" static --mode hri --subjects 10 --first-subject 0 $train_args --effects "$effects" --seed 1 --out "$train"
  # shellcheck disable=SC2086
  [ -f "$test" ] || "$BIN/simulate" static --mode hri --subjects 10 --first-subject 10 $test_args --effects "$effects" --seed 1 --out "$test"
done

[ -n "$features" ] || features=default
printf '| set | variant | feature | accuracy %% | FRR %% | wrong label %% | samples |\n|---|---|---|---|---|---|---|\n'
for s in $sets; do
  for v in $variants; do
    read -r train test <<< "$(files_for "$v")"
    for f in $features; do
      feature_args=()
      [ "$f" = default ] || feature_args=(--feature "$f")
      log="$EFFECTS/evaluate_${s}_${v}_$f.log"
      "$BIN/evaluate" --train "$train" --test "$test" --protocol loso --set "$s" "${feature_args[@]}" > "$log" 2>&1 || {
        echo "evaluate failed for $s $v $f (log: $log)" >&2; exit 1; }
      acc=$(sed -n 's/^accuracy_percent: //p' "$log" | tail -n1)
      rej=$(sed -n 's/^rejected: //p' "$log" | tail -n1)
      n=$(sed -n 's/^n_test: //p' "$log" | tail -n1)
      frr=$(awk -v r="$rej" -v n="$n" 'BEGIN { printf "%.2f", (n > 0) ? 100 * r / n : 0 }')
      wrong=$(awk -v a="$acc" -v f="$frr" 'BEGIN { printf "%.2f", 100 - a - f }')
      printf '| %s | %s | %s | %s | %s | %s | %s |\n' "$s" "$v" "$f" "$acc" "$frr" "$wrong" "$n"
    done
  done
done
