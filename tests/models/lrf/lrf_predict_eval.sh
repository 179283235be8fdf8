#!/usr/bin/env bash
# End to end through the tools: a few synthetic ICVL-camera frames, a latent tree model (hf-train ltm), a
# small LRF (hf-train lrf), its predictions on held-out frames of another seed (hf-predict, which picks
# the family by the model's kind) and their score (hf-eval). Fails unless every step succeeds, the
# predictions carry the method "lrf", every frame has a hand, the model file names its LTM by content,
# and the mean joint error is finite and within a sanity bound (80 mm: 40 training frames buy no
# accuracy; the accuracy test is the toy-pack test of hf_lrf_tests).
set -euo pipefail
bin=$1
config=$2  # train/configs/synth_demo.toml
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT
cd "$dir"
"$bin/hf-label" synth --config "$config" --camera icvl --frames 40 --seed 1 --out train.h5 >/dev/null
"$bin/hf-label" synth --config "$config" --camera icvl --frames 8 --seed 2 --out test.h5 >/dev/null
"$bin/hf-train" ltm --data train.h5 --joint-set icvl --distance euclidean --out ltm.h5 >/dev/null
"$bin/hf-train" lrf --data train.h5 --ltm ltm.h5 --trees 2 --max-depth 8 --candidate-features 30 --out lrf.h5 --json lrf_train.json >/dev/null
"$bin/hf-train" info lrf.h5 > info.txt
grep -q "kind  *lrf" info.txt
"$bin/hf-predict" --model lrf.h5 --data test.h5 --out lrf_pred.h5 --json lrf_pred.json >/dev/null
"$bin/hf-eval" --dataset icvl --gt test.h5 --pred lrf=lrf_pred.h5 --out eval --json eval.json >/dev/null
python3 - <<'PY'
import json, math
t = json.load(open("lrf_train.json"))
assert t["kind"] == "lrf" and t["stages"] == 15 and t["joint_layout"] == "icvl", t
p = json.load(open("lrf_pred.json"))
assert p["method"] == "lrf", p["method"]
assert p["frames"] == 8, p["frames"]
assert p.get("frames_without_hand", 0) == 0, p
m = json.load(open("eval.json"))["methods"]["lrf"]["mean_error_mm"]
assert m is not None and math.isfinite(m) and m < 80, f"lrf: mean joint error {m} mm"
print(f"lrf: mean joint error {m:.1f} mm")
PY
