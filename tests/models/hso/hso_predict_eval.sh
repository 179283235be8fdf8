#!/usr/bin/env bash
# hf-label synth -> hf-train hso -> hf-predict -> hf-eval on a few synthetic frames: the model kind
# chooses the Predictor, every frame gets a hand, the search's figures are reported, hf-eval scores it.
set -euo pipefail
bin=$1
config=$2
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT
cd "$dir"
"$bin/hf-label" synth --config "$config" --frames 30 --seed 1 --out train.h5 >/dev/null
"$bin/hf-label" synth --config "$config" --frames 4 --seed 2 --out test.h5 >/dev/null
"$bin/hf-train" hso --data train.h5 --trees 1 --max-depth 8 --candidate-features 30 --out hso.h5 --json train.json >/dev/null
"$bin/hf-predict" --model hso.h5 --data test.h5 --out pred.h5 --json pred.json --hso-hypotheses 2 --hso-samples 4 >/dev/null
"$bin/hf-eval" --dataset icvl --gt test.h5 --pred hso=pred.h5 --out eval --json eval.json >/dev/null
python3 - <<'PY'
import json, math
p = json.load(open("pred.json"))
assert p["method"] == "hso", p["method"]
assert p["frames"] == 4 and p.get("frames_without_hand", 0) == 0, p
assert 0 < p["hso_golden_cpu_us"] <= p["hso_frame_cpu_us"], p
t = json.load(open("train.json"))
assert t["training_data"]["poses_from_parameters"] == 30, t["training_data"]
assert len(t["partial_poses"]) == 12
m = json.load(open("eval.json"))["methods"]["hso"]["frame_mean_error_statistics"]["mean_mm"]
assert math.isfinite(m) and 0 < m < 200, m
print(f"hso on 4 frames: {m:.1f} mm")
PY
