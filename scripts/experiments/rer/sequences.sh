#!/usr/bin/env bash
# The RER on synthetic sequences (issue 17; models/rer/README.md "Synthetic sequences"): the train/test
# mismatch measured. RER models of run.sh's CDO tracker trained on 600 sequence frames of seed 1
# (train/configs/synth_sequences.toml: 5 sequences of 120 frames, half with the hand leaving the view)
# without and with tracked samples ([perturbation] tracked_samples = 1: also each frame's state when
# CDO tracks the sequences, what hf-predict applies the cascade to), against run.sh's RER (1,500
# independent frames), all scored by bench-rer on 600 sequence frames of seed 2 (the tracker's state
# carried within a sequence), and the paper's Fig. 17 drawn for the tracked-sample model.
#   scripts/experiments/rer/sequences.sh BUILD_BIN RUN_SH_OUT_DIR OUT_DIR
# RUN_SH_OUT_DIR holds run.sh's cdo.h5 and rer.h5. About 5 min per RER at load ~10 on 2 cores.
set -euo pipefail
bin=$1 base=$(cd "$2" && pwd) out=$3
here=$(cd "$(dirname "$0")/../../.." && pwd)
cfg=$here/train/configs
mkdir -p "$out" && cd "$out"

for seed in 1 2; do
  [ -f "seq_seed$seed.h5" ] || "$bin/hf-label" synth --config "$cfg/synth_sequences.toml" --frames 600 --seed "$seed" --out "seq_seed$seed.h5" >/dev/null
done
printf '[perturbation]\ntracked_samples = 1\n' > tracked.toml
OMP_NUM_THREADS=1 "$bin/hf-predict" bench-rer --model "$base/rer.h5" --data seq_seed2.h5 --json bench_seq_independent.json \
  | grep -E "mean joint error|RER:" | sed "s/^/RER of 1,500 independent frames: /"
for v in 0 1; do
  c=$cfg/rer_default.toml
  [ "$v" = 1 ] && c=tracked.toml
  [ -f "rer_seq_t$v.h5" ] || "$bin/hf-train" rer --tracker "$base/cdo.h5" --data seq_seed1.h5 --config "$c" --out "rer_seq_t$v.h5" \
    --json "rer_seq_t$v.train.json" >/dev/null
  OMP_NUM_THREADS=1 "$bin/hf-predict" bench-rer --model "rer_seq_t$v.h5" --data seq_seed2.h5 --json "bench_seq_t$v.json" \
    | grep -E "mean joint error|RER:|CDO \+ RER " | sed "s/^/RER of seed-1 sequences, tracked_samples $v: /"
done
python3 "$here/scripts/experiments/rer/fig17_svg.py" bench_seq_t1.json fig17_synth_sequences.svg \
  --title "Synthetic sequences, seed 2: CDO and CDO + RER (RER trained on seed-1 sequences)"

# The compact model file: run.sh's rer.h5 rewritten as format version 2 (folded tiers), both scored on
# run.sh's held-out frames: every frame's error must agree to the last digit.
if [ ! -f rer_compact.h5 ]; then "$bin/hf-train" rer-compact --model "$base/rer.h5" --out rer_compact.h5; fi
for m in "$base/rer.h5" rer_compact.h5; do
  OMP_NUM_THREADS=1 "$bin/hf-predict" bench-rer --model "$m" --data "$base/test.h5" --independent-frames --json "bench_$(basename "$m" .h5).json" >/dev/null
done
python3 - <<'PY'
import json, os
a, b = json.load(open("bench_rer.json")), json.load(open("bench_rer_compact.json"))
same = all(a[k] == b[k] for k in ("per_frame_cdo_error_mm", "per_frame_rer_error_mm", "mean_error_after_tier_mm"))
print(f"compact RER file: {os.path.getsize('rer_compact.h5')} bytes; every frame's error the same as the original's: {same}")
PY

# Tracked samples keep the model's bytes independent of the thread count.
printf '[perturbation]\nperturbations_per_frame = 1\ntracked_samples = 1\n[features]\nfeatures_per_joint = 50\n' > threads_tracked.toml
for t in 1 2; do
  OMP_NUM_THREADS=$t "$bin/hf-train" rer --tracker "$base/cdo.h5" --data seq_seed1.h5 --config threads_tracked.toml --out "threads_tracked$t.h5" >/dev/null
done
cmp threads_tracked1.h5 threads_tracked2.h5 && echo "hf-train rer with tracked samples: the same bytes on 1 and 2 threads"
