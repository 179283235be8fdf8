#!/usr/bin/env bash
# The residual error regressor on real frames (issue 17; models/rer/README.md "CVAR"): CVAR P1 + P3
# relabelled (hf-label relabel, the settings of labeling/README.md) train the hand-part forest, the CDO
# tracker (theta_h measured on their part labels; real-frame segmentation nearest-component, the
# tracker's default) and the RER; P4 and P5 are the test frames, each folder one sequence (the tracker
# carries its state from frame to frame within a folder and is reset at the folder's first frame).
# Scored by hf-predict bench-rer (single thread: error after each tier, frames made worse, speed) and
# by hf-eval on hf-predict's predictions (CDO alone = --rer-tiers 0, CDO + RER), drawn as the paper's
# Fig. 17 (fig17_svg.py). Then a diagnostic split, P1 + P3 + P4 -> P5 (the forest of P1 + P3 does not
# carry over to P4 and P5, whose hands are nearer the camera: 335-367 mm against 518-526 mm), with
# the RER trained without and with tracked samples ([perturbation] tracked_samples = 1).
#   scripts/experiments/rer/cvar.sh BUILD_BIN OUT_DIR [CVAR_ROOT]
# CVAR_ROOT defaults to ../shared/data/cvar beside the checkout. Running time on the shared 2-core
# machine at load ~10: 1 min to relabel, 2 min per forest, 3-5 min per RER, 1 min to score.
set -euo pipefail
bin=$1 out=$2
here=$(cd "$(dirname "$0")/../../.." && pwd)
root=${3:-$here/../shared/data/cvar}
cfg=$here/train/configs
plot=$here/scripts/experiments/rer/fig17_svg.py
mkdir -p "$out" && root=$(cd "$root" && pwd) && cd "$out"

relabel=(--dataset cvar --root "$root" --wrist-weight 0.1 --surface-offset-mm 8)
[ -f cvar_train.h5 ] || "$bin/hf-label" relabel "${relabel[@]}" --sequences P1 P3 --out cvar_train.h5 --json relabel_train.json >/dev/null
[ -f cvar_test.h5 ] || "$bin/hf-label" relabel "${relabel[@]}" --sequences P4 P5 --out cvar_test.h5 --json relabel_test.json >/dev/null
for p in P4 P5; do
  [ -f "cvar_$p.h5" ] || "$bin/hf-label" relabel "${relabel[@]}" --sequences "$p" --out "cvar_$p.h5" >/dev/null
done
# The forest of README.md's CVAR row (6 trees, 500 pixels per frame: few frames, so more pixels each).
[ -f forest.h5 ] || "$bin/hf-train" rdf --data cvar_train.h5 --config "$cfg/rdf_default.toml" --trees 6 --pixels-per-image 500 \
  --out forest.h5 --json forest_train.json >/dev/null
[ -f cdo.h5 ] || "$bin/hf-train" cdo --forest forest.h5 --data cvar_train.h5 --out cdo.h5 >/dev/null
[ -f rer.h5 ] || "$bin/hf-train" rer --tracker cdo.h5 --data cvar_train.h5 --config "$cfg/rer_default.toml" --out rer.h5 \
  --json rer_train.json >/dev/null

# bench-rer follows the pack's sequences (P4, P5): the tracker's state is carried within a folder.
OMP_NUM_THREADS=1 "$bin/hf-predict" bench-rer --model rer.h5 --data cvar_test.h5 --json bench_rer_cvar.json
for tiers in 0 1 2; do
  [ -f "pred_tiers$tiers.h5" ] || "$bin/hf-predict" --model rer.h5 --data cvar_test.h5 --out "pred_tiers$tiers.h5" --rer-tiers "$tiers" >/dev/null
done
"$bin/hf-eval" --dataset cvar --gt cvar_test.h5 --pred CDO=pred_tiers0.h5 --pred CDO+RER1=pred_tiers1.h5 --pred CDO+RER2=pred_tiers2.h5 \
  --out eval | sed -n '1,/^$/p'
python3 "$plot" bench_rer_cvar.json fig17_cvar_p4_p5.svg --title "CVAR P4, P5 (forest, CDO, RER trained on P1 + P3): CDO and CDO + RER"
# The forest on each test folder (per-pixel accuracy against the relabelled parts).
for p in P4 P5; do
  "$bin/hf-predict" --model forest.h5 --data "cvar_$p.h5" --segmentation nearest-component --out "forest_pred_$p.h5" \
    | grep -E "mean \(class\)" | sed "s/^/forest of P1+P3 on $p: /"
done

# Diagnostic split: P1 + P3 + P4 train, P5 test.
[ -f forest_p134.h5 ] || "$bin/hf-train" rdf --data cvar_train.h5 --data cvar_P4.h5 --config "$cfg/rdf_default.toml" --trees 6 \
  --pixels-per-image 500 --out forest_p134.h5 >/dev/null
"$bin/hf-predict" --model forest_p134.h5 --data cvar_P5.h5 --segmentation nearest-component --out forest_p134_P5.h5 \
  | grep -E "mean \(class\)" | sed "s/^/forest of P1+P3+P4 on P5: /"
[ -f cdo_p134.h5 ] || "$bin/hf-train" cdo --forest forest_p134.h5 --data cvar_train.h5 --data cvar_P4.h5 --out cdo_p134.h5 >/dev/null
printf '[perturbation]\ntracked_samples = 1\n' > tracked.toml
for v in 0 1; do
  c=$cfg/rer_default.toml
  [ "$v" = 1 ] && c=tracked.toml
  [ -f "rer_p134_t$v.h5" ] || "$bin/hf-train" rer --tracker cdo_p134.h5 --data cvar_train.h5 --data cvar_P4.h5 --config "$c" \
    --out "rer_p134_t$v.h5" --json "rer_p134_t$v.train.json" >/dev/null
  OMP_NUM_THREADS=1 "$bin/hf-predict" bench-rer --model "rer_p134_t$v.h5" --data cvar_P5.h5 --json "bench_rer_p5_t$v.json" \
    | grep -E "mean joint error|RER:|CDO \+ RER " | sed "s/^/P5, tracked_samples $v: /"
done
python3 "$plot" bench_rer_p5_t1.json fig17_cvar_p5.svg --title "CVAR P5 (forest, CDO, RER trained on P1 + P3 + P4): CDO and CDO + RER"
for tiers in 0 1 2; do
  [ -f "p5_tiers$tiers.h5" ] || "$bin/hf-predict" --model rer_p134_t0.h5 --data cvar_P5.h5 --out "p5_tiers$tiers.h5" --rer-tiers "$tiers" >/dev/null
done
"$bin/hf-eval" --dataset cvar --gt cvar_P5.h5 --pred CDO=p5_tiers0.h5 --pred CDO+RER1=p5_tiers1.h5 --pred CDO+RER2=p5_tiers2.h5 \
  --out eval_p5 | sed -n '1,/^$/p'
