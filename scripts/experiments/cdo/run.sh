#!/usr/bin/env bash
# The CDO tracker's measurements (issue 16; models/cdo/README.md "Measured"): on synthetic sequences
# (train/configs/synth_sequences.toml, test seed 2; forest and tracker trained on synth_demo frames of
# seed 1) CDO with its state carried against the pixel forest's mean-shift joints, scored by hf-eval
# (per-frame error and cumulative mean error); the recovery after a forced failure (paper Fig. 13);
# bench-cdo's before/after table of the point-target change and its true-pose check; and the SVG
# plots of models/cdo/docs/ (scripts/experiments/cdo/plots.py).
#   scripts/experiments/cdo/run.sh BUILD_BIN OUT_DIR [DOCS_DIR]
# Running time on the shared 2-core machine at load ~11: about 3 min (data 20 s, forest 30 s on one
# thread, trackers 15 s, benches 45 s, hf-predict and hf-eval 1.5 min).
set -euo pipefail
bin=$1 out=$2 docs=${3:-}
here=$(cd "$(dirname "$0")/../../.." && pwd)
cfg=$here/train/configs
mkdir -p "$out" && cd "$out"

[ -f train.h5 ] || "$bin/hf-label" synth --config "$cfg/synth_demo.toml" --frames 1500 --seed 1 --out train.h5 >/dev/null
[ -f seq_test.h5 ] || "$bin/hf-label" synth --config "$cfg/synth_sequences.toml" --frames 600 --seed 2 --out seq_test.h5 >/dev/null
[ -f forest.h5 ] || OMP_NUM_THREADS=1 "$bin/hf-train" rdf --data train.h5 --config "$cfg/rdf_default.toml" --trees 6 --out forest.h5 >/dev/null
[ -f cdo.h5 ] || "$bin/hf-train" cdo --forest forest.h5 --data train.h5 --out cdo.h5 >/dev/null
printf '[solver]\npoint_visible_surface = true\n' > visible.toml
[ -f cdo_visible.h5 ] || "$bin/hf-train" cdo --config visible.toml --forest forest.h5 --data train.h5 --out cdo_visible.h5 >/dev/null

# bench-cdo, one thread: the closest-point targets (default) against the camera-facing ones, with the
# forest's labels and with the pack's own; the true-pose check of the body model.
for m in cdo cdo_visible; do
  for labels in forest pack; do
    flag=$([ $labels = pack ] && echo --pack-labels || true)
    OMP_NUM_THREADS=1 "$bin/hf-predict" bench-cdo --model $m.h5 --data seq_test.h5 $flag --json bench_${m}_$labels.json \
      | grep -E "mean joint error|on the frames|CDO:|CDO total|load" | sed "s/^/$m $labels: /"
  done
done
OMP_NUM_THREADS=1 "$bin/hf-predict" bench-cdo --model cdo.h5 --data seq_test.h5 --pack-labels --true-pose-check --json bench_true_pose.json \
  | grep -A2 "true pose:"
# Unrelated poses (the README's earlier row), state reset every frame.
[ -f test.h5 ] || "$bin/hf-label" synth --config "$cfg/synth_demo.toml" --frames 200 --seed 2 --out test.h5 >/dev/null
OMP_NUM_THREADS=1 "$bin/hf-predict" bench-cdo --model cdo.h5 --data test.h5 --independent-frames --json bench_independent.json \
  | grep -E "mean joint error|on the frames" | sed "s/^/independent: /"

# hf-predict over the sequences (the tracker resets at each sequence), the mean-shift peer, and the
# forced failures before frame 80 of every sequence (where every sequence shows the hand): the hand
# turned by 90 and by 30 degrees, with the lost-track test (default) and without it (a tracker whose
# lost_surface_distance_mm is 500: the simulation alone must pull the hand back).
printf '[tracking]\nlost_surface_distance_mm = 500.0\n' > nolost.toml
[ -f cdo_nolost.h5 ] || "$bin/hf-train" cdo --config nolost.toml --forest forest.h5 --data train.h5 --out cdo_nolost.h5 >/dev/null
"$bin/hf-predict" --model cdo.h5 --data seq_test.h5 --out pred_cdo.h5 --json pred_cdo.json >/dev/null
"$bin/hf-predict" --model cdo_nolost.h5 --data seq_test.h5 --out pred_cdo_nolost.h5 >/dev/null
# The peer on every valid pixel (synthetic frames hold only the hand and forearm: its best case without
# the ground truth; its default, joint-radius, reads the ground truth), 1,000 pixels as bench-cdo.
"$bin/hf-predict" --model forest.h5 --data seq_test.h5 --segmentation all-valid --max-pixels 1000 --out pred_mean_shift.h5 >/dev/null
for m in cdo cdo_nolost; do
  for roll in 90 30; do
    "$bin/hf-predict" --model $m.h5 --data seq_test.h5 --out pred_${m}_fail$roll.h5 --cdo-force-failure-at 80 --cdo-failure-roll-deg $roll \
      --json pred_${m}_fail$roll.json >/dev/null
  done
done
"$bin/hf-eval" --gt seq_test.h5 --pred CDO=pred_cdo.h5 --pred MeanShift=pred_mean_shift.h5 --pred CDOnolost=pred_cdo_nolost.h5 \
  --pred CDOfail90=pred_cdo_fail90.h5 --pred CDOfail30=pred_cdo_fail30.h5 \
  --pred CDOnolostfail90=pred_cdo_nolost_fail90.h5 --pred CDOnolostfail30=pred_cdo_nolost_fail30.h5 --out eval >/dev/null
python3 "$here/scripts/experiments/cdo/plots.py" eval 80 ${docs:+"$docs"}
