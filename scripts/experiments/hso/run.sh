#!/usr/bin/env bash
# HSO (issue 18) on synthetic ICVL-camera frames (train/configs/synth_demo.toml; train seed 1, test
# seed 2): trains HSO, the holistic regression forest and the hand-part forest (whose joints are
# per-part mean shift) on the same pack, then on the same test frames, one thread each:
#   - accuracy against time, M = 30 against M = 1 over a sweep of N (paper Fig. 5a)
#   - a small N x M grid (paper Fig. 5b)
#   - the baselines' mean error and fps
# All scored by hf-eval (ICVL joint set). Writes OUT/results.csv and prints it: method, N, M, mean
# error mm, process CPU ms per frame (user + system of the whole hf-predict run on one thread, over
# the frames: reading and model loading included, the same for every method, and not inflated by
# the machine's load as wall time is), HSO's own thread-CPU ms per frame and the golden energy's share
# of it, the load average.
#   scripts/experiments/hso/run.sh [OUT_DIR] [TRAIN_FRAMES] [TEST_FRAMES]
# Running time: about 25 minutes on the shared 2-core machine (load average 12-18) with the defaults
# (1500 training frames, 200 test frames): HSO trains in ~2 min, the hand-part forest in ~8 min, the
# holistic forest in ~3 min, the 26 prediction runs (2 baselines, 24 HSO) in ~15 min.
set -euo pipefail
ROOT=$(cd "$(dirname "${BASH_SOURCE[0]}")/../../.." && pwd)
BIN=${HANDFORGE_BUILD_DIR:-$ROOT/build}/bin
OUT=${1:-$ROOT/hso-experiment-out}
TRAIN_FRAMES=${2:-1500}
TEST_FRAMES=${3:-200}
CONFIG=$ROOT/train/configs/synth_demo.toml
mkdir -p "$OUT"
cd "$OUT"
loadavg() { cut -d' ' -f1 /proc/loadavg; }

[ -f train.h5 ] || "$BIN/hf-label" synth --config "$CONFIG" --frames "$TRAIN_FRAMES" --seed 1 --out train.h5 >/dev/null
[ -f test.h5 ] || "$BIN/hf-label" synth --config "$CONFIG" --frames "$TEST_FRAMES" --seed 2 --out test.h5 >/dev/null
[ -f hso.h5 ] || "$BIN/hf-train" hso --data train.h5 --out hso.h5 --json hso_train.json >/dev/null
[ -f holistic.h5 ] || "$BIN/hf-train" holistic --data train.h5 --out holistic.h5 --json holistic_train.json >/dev/null
[ -f rdf.h5 ] || "$BIN/hf-train" rdf --config "$ROOT/train/configs/rdf_default.toml" --data train.h5 --out rdf.h5 >/dev/null

echo "method,N,M,mean_error_mm,cpu_ms_per_frame,hso_cpu_ms_per_frame,golden_share,load" > results.csv
# One prediction run on one thread, scored by hf-eval; appends a row.
score() {  # name model [hf-predict flags...]
  local name=$1 model=$2
  shift 2
  /usr/bin/time -f "%U %S" -o "cpu_$name.txt" "$BIN/hf-predict" --threads 1 --model "$model" --data test.h5 --out "pred_$name.h5" \
    --json "pred_$name.json" "$@" >/dev/null
  "$BIN/hf-eval" --dataset icvl --gt test.h5 --pred "$name=pred_$name.h5" --out "eval_$name" --json "eval_$name.json" >/dev/null
  python3 - "$name" "$(loadavg)" <<'PY' >> results.csv
import json, sys
name, load = sys.argv[1], sys.argv[2]
p = json.load(open(f"pred_{name}.json"))
e = json.load(open(f"eval_{name}.json"))["methods"][name]["frame_mean_error_statistics"]["mean_mm"]
frames = p["frames"]
user, system = map(float, open(f"cpu_{name}.txt").read().split()[-2:])
cpu_ms = 1000.0 * (user + system) / frames
hso_ms, share = float("nan"), float("nan")
if "hso_frame_cpu_us" in p:
    hso_ms = p["hso_frame_cpu_us"] / frames / 1000.0
    share = p["hso_golden_cpu_us"] / max(1, p["hso_frame_cpu_us"])
n, m = (name.split("_")[1:] + ["", ""])[:2] if name.startswith("hso") else ("", "")
print(f"{name.split('_')[0]},{n[1:]},{m[1:]},{e:.2f},{cpu_ms:.2f},{hso_ms:.3f},{share:.3f},{load}")
PY
}

score holistic holistic.h5
score rdf rdf.h5
# Fig. 5a: M = 30 and M = 1 over N; Fig. 5b: the N x M grid (M = 1, 5, 10, 30, 60 at N = 1, 5, 10, 20).
for N in 1 2 5 10 20 40; do
  for M in 1 30; do score "hso_N${N}_M${M}" hso.h5 --hso-hypotheses "$N" --hso-samples "$M"; done
done
for N in 1 5 10 20; do
  for M in 5 10 60; do score "hso_N${N}_M${M}" hso.h5 --hso-hypotheses "$N" --hso-samples "$M"; done
done
column -s, -t results.csv
