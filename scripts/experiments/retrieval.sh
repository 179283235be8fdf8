#!/usr/bin/env bash
# Hierarchical nearest-neighbour retrieval (issue 19, models/retrieval/README.md): the ablation
# (kd-tree alone, + chamfer re-ranking, + clustering and temporal blending, + large-database
# refinement) with each stage's query time on one thread, on synthetic sequences (the hand leaves
# and comes back in half of them), the frames to recover after the hand returns, and the database's
# build time and size on disk.
#   scripts/experiments/retrieval.sh [BUILD_BIN] [OUT_DIR] [ENTRIES] [SMALL]
# Running time on the 2-core machine shared with other sessions: 5 min for the 100,000-entry database
# at load 8-11 (16 min at load 13-17) and 1-3 min of queries (5 runs × 1,200 frames on one thread).
# Speed per stage in CPU time: hf-predict bench-retrieval --model db.h5 --data seq_test.h5 --frames 1200.
set -euo pipefail
root=$(cd "$(dirname "$0")/../.." && pwd)
bin=$(cd "${1:-$root/build/bin}" && pwd)
out=${2:-/tmp/retrieval_experiment}
entries=${3:-100000}
small=${4:-3000}
mkdir -p "$out"
cd "$out"
if [ ! -f db.h5 ]; then
  /usr/bin/time -v "$bin/hf-train" retrieval --synth-config "$root/train/configs/synth_demo.toml" --seed 1 \
    --entries "$entries" --small "$small" --out db.h5 --json db.json 2> db_time.txt
fi
[ -f seq_test.h5 ] || "$bin/hf-label" synth --config "$root/train/configs/synth_sequences.toml" --frames 1200 --seed 2 --out seq_test.h5 >/dev/null
cut -d' ' -f1-3 /proc/loadavg > load_before.txt
preds=()
# name:flags — the four stages at their defaults, and the refinement with the smoothness term on.
for run in "kdtree:--retrieval-stage kdtree" "chamfer:--retrieval-stage chamfer" "blend:--retrieval-stage blend" \
           "refine:--retrieval-stage refine" "refine_smooth:--retrieval-stage refine --retrieval-smooth-weight 0.5"; do
  name=${run%%:*}
  # shellcheck disable=SC2086  # the flags split into words on purpose
  "$bin/hf-predict" --threads 1 --model db.h5 --data seq_test.h5 ${run#*:} --out pred_$name.h5 --json pred_$name.json >/dev/null
  preds+=(--pred "$name=pred_$name.h5")
done
cut -d' ' -f1-3 /proc/loadavg > load_after.txt
"$bin/hf-eval" --dataset icvl --gt seq_test.h5 "${preds[@]}" --out eval --json eval.json --no-html >/dev/null
/usr/bin/python3 "$root/scripts/experiments/retrieval_table.py" "$out" | tee table.md
