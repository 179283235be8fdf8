#!/usr/bin/env bash
# End to end through the tools: a small retrieval database (hf-train retrieval, 300 rendered entries,
# 100 small), its four search stages on held-out frames of another seed (hf-predict, which picks the
# family by the model's kind), and their scores (hf-eval). Fails unless every step succeeds, each run
# carries its stage's method, every frame has a hand, and the mean joint error is finite and within a
# sanity bound (80 mm: 300 entries buy little accuracy; the search's exactness is tested in
# hf_retrieval_tests).
set -euo pipefail
bin=$1
config=$2  # train/configs/synth_demo.toml
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT
cd "$dir"
"$bin/hf-train" retrieval --synth-config "$config" --seed 1 --entries 300 --small 100 --pca-rows 100 --out db.h5 --json db.json >/dev/null
"$bin/hf-label" synth --config "$config" --camera icvl --frames 8 --seed 2 --out test.h5 >/dev/null
for stage in kdtree chamfer blend refine; do
  "$bin/hf-predict" --threads 1 --model db.h5 --data test.h5 --retrieval-stage $stage --out ${stage}_pred.h5 --json ${stage}_pred.json >/dev/null
  "$bin/hf-eval" --dataset icvl --gt test.h5 --pred $stage="${stage}_pred.h5" --out eval-$stage --json eval-$stage.json --no-plots --no-html >/dev/null
  python3 - "$stage" <<'PY'
import json, math, sys
stage = sys.argv[1]
p = json.load(open(f"{stage}_pred.json"))
assert p["method"] == f"retrieval-db-{stage}", p["method"]
assert p["frames"] == 8, p["frames"]
assert p.get("retrieval_no_hand_frames", 0) == 0, p
assert (p.get("retrieval_samples", 0) > 0) == (stage == "refine"), p
e = json.load(open(f"eval-{stage}.json"))
def find(o):
    if isinstance(o, dict):
        for k, v in o.items():
            if k in ("mean_error_mm", "mean_joint_error_mm") and isinstance(v, (int, float)):
                return v
            r = find(v)
            if r is not None:
                return r
    if isinstance(o, list):
        for v in o:
            r = find(v)
            if r is not None:
                return r
    return None
m = find(e)
assert m is not None, "no mean error in " + json.dumps(e)[:400]
assert math.isfinite(m) and m < 80, f"{stage}: mean joint error {m} mm"
print(f"{stage}: mean joint error {m:.1f} mm")
PY
done
