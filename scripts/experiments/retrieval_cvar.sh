#!/usr/bin/env bash
# Hierarchical retrieval on real frames (issue 19, models/retrieval/README.md): CVAR, trained on the
# folders P1 + P3 and tested on the held-out P4 + P5 (752 consecutive frames, tracked in order, the
# state reset between the folders). Two databases over the same 100,000 rendered entries (the CVAR
# camera, train/configs/synth_cvar_retrieval.toml, seed 1): the small database rendered only, and the
# same with every P1 + P3 frame added as a real small entry (matched to its IK-fitted pose, hf-label
# relabel). Queries and real entries segmented by bottom-edge (250 mm): every P1 and P3 frame holds a
# fixed blob nearer than 200 mm that nearest-component takes for the hand (models/retrieval/README.md).
# The four stages of each scored by hf-eval; the per-frame error plot of the ablation.
#   scripts/experiments/retrieval_cvar.sh [BUILD_BIN] [OUT_DIR] [CVAR_ROOT] [ENTRIES] [SYNTH_EVAL_DIR]
# SYNTH_EVAL_DIR: the eval folder of scripts/experiments/retrieval.sh, for the plot's synthetic panel.
# Running time on the 2-core machine shared with other sessions (load average 8-11): about 8 min per
# database (render 5.5 min on 2 threads), 2 min of queries.
set -euo pipefail
root=$(cd "$(dirname "$0")/../.." && pwd)
bin=$(cd "${1:-$root/build/bin}" && pwd)
out=${2:-/tmp/retrieval_cvar_experiment}
cvar=${3:-$root/../shared/data/cvar}
entries=${4:-100000}
synth_eval=${5:-/tmp/retrieval_experiment/eval}
mkdir -p "$out"
cd "$out"
[ -f cvar_p1p3.h5 ] || "$bin/hf-label" relabel --dataset cvar --root "$cvar" --sequences P1 P3 --wrist-weight 0.1 --surface-offset-mm 8 \
  --out cvar_p1p3.h5 --json cvar_p1p3.json >/dev/null
[ -f cvar_p4p5.h5 ] || "$bin/hf-data" convert --dataset cvar --root "$cvar" --sequence P4 P5 --out cvar_p4p5.h5 >/dev/null
common=(--synth-config "$root/train/configs/synth_cvar_retrieval.toml" --seed 1 --entries "$entries" --small 3000
        --segmentation bottom-edge --segment-radius-mm 250)
[ -f db_rendered.h5 ] || "$bin/hf-train" retrieval "${common[@]}" --out db_rendered.h5 --json db_rendered.json >db_rendered.log
[ -f db_real.h5 ] || "$bin/hf-train" retrieval "${common[@]}" --real-pack cvar_p1p3.h5 --out db_real.h5 --json db_real.json >db_real.log
cut -d' ' -f1-3 /proc/loadavg > load_before.txt
for db in rendered real; do
  preds=()
  mkdir -p "$db"
  for stage in kdtree chamfer blend refine; do
    "$bin/hf-predict" --threads 1 --model "db_$db.h5" --data cvar_p4p5.h5 --retrieval-stage $stage --out "$db/pred_$stage.h5" \
      --json "$db/pred_$stage.json" >/dev/null
    preds+=(--pred "$stage=$db/pred_$stage.h5")
  done
  "$bin/hf-eval" --dataset cvar --gt cvar_p4p5.h5 "${preds[@]}" --out "$db/eval" --json "$db/eval.json" --no-html | tee "$db/eval.txt"
done
cut -d' ' -f1-3 /proc/loadavg > load_after.txt
panels=("CVAR P4 + P5, small database rendered only=rendered/eval" "CVAR P4 + P5, small database + the real P1 + P3 frames=real/eval")
[ -d "$synth_eval" ] && panels=("synthetic sequences (first 3 of 10; the hand leaves and returns in the first)=$synth_eval@0:360" "${panels[@]}")
/usr/bin/python3 "$root/scripts/experiments/retrieval_plot.py" per_frame_error.svg "${panels[@]}"
echo "plot: $out/per_frame_error.svg"
