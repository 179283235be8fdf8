#!/usr/bin/env bash
# The residual error regressor's measurements (issue 17; models/rer/README.md): CDO alone against
# CDO + RER on held-out synthetic frames of train/configs/synth_demo.toml (training seed 1, test seed 2),
# scored by hf-predict bench-rer (single thread: error after each tier, frames made worse, speed) and
# by hf-eval on hf-predict's predictions; then error against features per joint and radius (smaller
# training runs), and the same model bytes from hf-train rer on 1 and 2 threads.
#   scripts/experiments/rer/run.sh BUILD_BIN OUT_DIR [--no-sweeps]
# Running time on the shared 2-core machine at load ~12-17 (other sessions building): about 12 min for
# the data, forest, tracker and default RER (its training 9.5 min wall, 2 min CPU), 3 min for the
# benches, hf-predict and hf-eval, and about 2.5 min per sweep point (7 of them with the thread check).
set -euo pipefail
bin=$1 out=$2 sweeps=${3:-}
here=$(cd "$(dirname "$0")/../../.." && pwd)
cfg=$here/train/configs
mkdir -p "$out" && cd "$out"

# Data, forest, tracker (as README.md's CDO row: 6 trees on 1,500 frames of seed 1).
[ -f train.h5 ] || "$bin/hf-label" synth --config "$cfg/synth_demo.toml" --frames 1500 --seed 1 --out train.h5
[ -f test.h5 ] || "$bin/hf-label" synth --config "$cfg/synth_demo.toml" --frames 200 --seed 2 --out test.h5
[ -f forest.h5 ] || "$bin/hf-train" rdf --data train.h5 --config "$cfg/rdf_default.toml" --trees 6 --out forest.h5
[ -f cdo.h5 ] || "$bin/hf-train" cdo --forest forest.h5 --data train.h5 --out cdo.h5

# The RER at the paper's settings (train/configs/rer_default.toml).
[ -f rer.h5 ] || "$bin/hf-train" rer --tracker cdo.h5 --data train.h5 --config "$cfg/rer_default.toml" --out rer.h5 --json rer_train.json
OMP_NUM_THREADS=1 "$bin/hf-predict" bench-rer --model rer.h5 --data test.h5 --independent-frames --json bench_rer.json

# hf-eval: CDO alone (--rer-tiers 0), one tier, both tiers. hf-predict follows the pack's sequences:
# hf-label synth's frames are one sequence "synth", so here the tracker carries its state across
# unrelated poses (bench-rer --independent-frames above resets it every frame).
for tiers in 0 1 2; do
  "$bin/hf-predict" --model rer.h5 --data test.h5 --out "pred_tiers$tiers.h5" --rer-tiers "$tiers" >/dev/null
done
"$bin/hf-eval" --gt test.h5 --pred CDO=pred_tiers0.h5 --pred CDO+RER1=pred_tiers1.h5 --pred CDO+RER2=pred_tiers2.h5 --out eval >/dev/null
python3 - <<'PY'
import json
s = json.load(open("eval/summary.json"))
for name, m in s.get("methods", s).items():
    if isinstance(m, dict) and "mean_error_mm" in m:
        print(f"hf-eval {name:10s} mean {m['mean_error_mm']:.2f} mm")
PY

# Synthetic sequences (train/configs/synth_sequences.toml, seed 2): the tracker carries its state in a sequence.
[ -f seq_test.h5 ] || "$bin/hf-label" synth --config "$cfg/synth_sequences.toml" --frames 600 --seed 2 --out seq_test.h5
OMP_NUM_THREADS=1 "$bin/hf-predict" bench-rer --model rer.h5 --data seq_test.h5 --json bench_rer_seq.json

if [ "$sweeps" != "--no-sweeps" ]; then
  # Sweeps on 500 training frames, 2 perturbations each (cheaper than the default run).
  [ -f train500.h5 ] || "$bin/hf-label" synth --config "$cfg/synth_demo.toml" --frames 500 --seed 1 --out train500.h5
  sweep() {  # name, then TOML lines
    local name=$1; shift
    { printf '[perturbation]\nperturbations_per_frame = 2\n'; printf '%s\n' "$@"; } > "sweep_$name.toml"
    [ -f "sweep_$name.h5" ] || "$bin/hf-train" rer --tracker cdo.h5 --data train500.h5 --config "sweep_$name.toml" --out "sweep_$name.h5" >/dev/null
    OMP_NUM_THREADS=1 "$bin/hf-predict" bench-rer --model "sweep_$name.h5" --data test.h5 --independent-frames --json "sweep_$name.json" \
      | grep -E "mean joint error|RER:" | sed "s/^/$name /"
  }
  for f in 50 200 500; do sweep "f$f" '[features]' "features_per_joint = $f"; done
  for r in 10 40; do sweep "r$r" '[features]' "radius_mm = $r.0"; done
  sweep tiers3 '[cascade]' 'tiers = 3'
  # Same seed, same model bytes on 1 and 2 threads (hf-train rer end to end).
  printf '[perturbation]\nperturbations_per_frame = 2\n[features]\nfeatures_per_joint = 50\n' > threads.toml
  head_frames=train500.h5
  OMP_NUM_THREADS=1 "$bin/hf-train" rer --tracker cdo.h5 --data "$head_frames" --config threads.toml --out threads1.h5 >/dev/null
  OMP_NUM_THREADS=2 "$bin/hf-train" rer --tracker cdo.h5 --data "$head_frames" --config threads.toml --out threads2.h5 >/dev/null
  cmp threads1.h5 threads2.h5 && echo "hf-train rer: the same bytes on 1 and 2 threads"
fi
