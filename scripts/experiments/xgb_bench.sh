#!/usr/bin/env bash
# Issue 23: ours against XGBoost hist (random-forest mode) at the demo size and at 10x, one core and
# all cores, at equal or better accuracy (hf-train bench --tree-sweep), and hf-label synth with the
# pack written against synthesis alone (hf-label bench, both chunk encoders, 12,000 frames).
#   scripts/experiments/xgb_bench.sh [BUILD_BIN] [OUT_DIR]
# Running time on the 2-core machine shared with four other sessions (load 8-17): packs 2 min, demo
# bench 5 min, hf-label bench 5 min; the 10x bench needs ~20 CPU min: 9 min at load 4 (at load 13-17 it
# got 16 % of a core and did not finish in 39 min).
set -euo pipefail
root=$(cd "$(dirname "$0")/../.." && pwd)
bin=$(cd "${1:-$root/build/bin}" && pwd)
out=${2:-/tmp/xgb_bench_experiment}
mkdir -p "$out"
cd "$out"
for spec in "train_1500 1500 1" "test_200 200 2" "train_15000 15000 1"; do
  set -- $spec
  [ -f "$1.h5" ] || "$bin/hf-label" synth --config "$root/train/configs/synth_demo.toml" --frames "$2" --seed "$3" --out "$1.h5" >/dev/null
done
"$bin/hf-train" bench --train train_1500.h5 --test test_200.h5 --tree-sweep 2 3 4 --scoring-sample-sweep 10000 --no-opencv \
  --json demo.json | tee demo.txt
"$bin/hf-train" bench --train train_15000.h5 --test test_200.h5 --tree-sweep 4 6 --scoring-sample-sweep 10000 --no-opencv \
  --json tenx.json | tee tenx.txt
"$bin/hf-label" bench --frames 12000 --root '' --relabel-frames 0 --json label.json | tee label.txt
