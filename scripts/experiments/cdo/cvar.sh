#!/usr/bin/env bash
# CDO on real frames (issue 16; models/cdo/README.md "CVAR"): the CVAR folders relabelled by IK + ray
# casting (labeling/README.md's settings), the pixel forest trained on P1 + P3, the tracker on the same
# packs with its default real-frame segmentation (nearest-component, 30 mm steps, 1,000 px) at the 250 mm
# radius that keeps 95.5 % of the CVAR hand (models/segmentation/README.md), tested on P4 and P5 as
# sequences (their frames are consecutive: the annotated joints move by a median 4 mm between frames,
# at most 26 mm). bench-cdo against the forest's mean-shift joints on the same frames, one thread.
#   scripts/experiments/cdo/cvar.sh BUILD_BIN OUT_DIR [CVAR_ROOT]
# Running time on the shared 2-core machine at load ~15: about 6 min (relabelling 4 frames/s, forest 1 min).
set -euo pipefail
bin=$1 out=$2 root=${3:-$(cd "$(dirname "$0")/../../.." && pwd)/../shared/data/cvar}
here=$(cd "$(dirname "$0")/../../.." && pwd)
mkdir -p "$out" && cd "$out"
relabel() {  # pack, folders
  local pack=$1; shift
  [ -f "$pack" ] || "$bin/hf-label" relabel --dataset cvar --root "$root" --sequences "$@" --wrist-weight 0.1 --surface-offset-mm 8 \
    --out "$pack" >/dev/null
}
relabel train.h5 P1 P3
relabel p4.h5 P4
relabel p5.h5 P5
[ -f forest.h5 ] || OMP_NUM_THREADS=1 "$bin/hf-train" rdf --data train.h5 --config "$here/train/configs/rdf_default.toml" --trees 6 \
  --out forest.h5 >/dev/null
printf '[segmentation]\nradius_mm = 250.0\n' > cvar_cdo.toml
[ -f cdo.h5 ] || "$bin/hf-train" cdo --config cvar_cdo.toml --forest forest.h5 --data train.h5 --out cdo.h5 >/dev/null
for p in p4 p5; do
  for labels in forest pack; do
    flag=$([ $labels = pack ] && echo --pack-labels || true)
    OMP_NUM_THREADS=1 "$bin/hf-predict" bench-cdo --model cdo.h5 --data $p.h5 $flag --json bench_${p}_$labels.json \
      | grep -E "mean joint error|on the frames|CDO:|CDO total" | sed "s/^/$p $labels: /"
  done
done
