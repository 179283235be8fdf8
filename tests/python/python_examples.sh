#!/usr/bin/env bash
# python/ against the tools: a forest trained and applied by hf-train / hf-predict (segmentation
# radius and the posterior filter on), then walk_forest.py (h5py + numpy) must give the same label
# on every pixel, and the readers must see the pack's and the predictions' frames and joints.
# Exit 77 (skipped) when no Python with h5py is installed (scripts/setup installs python3-h5py).
set -euo pipefail
bin=$1 python_dir=$2
py=""
for candidate in python3 /usr/bin/python3; do
  if command -v "$candidate" >/dev/null && "$candidate" -c "import h5py, numpy" 2>/dev/null; then py=$candidate; break; fi
done
[ -n "$py" ] || { echo "skipped: no python3 with h5py and numpy"; exit 77; }
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cd "$work"
"$bin/hf-label" synth --camera icvl --frames 12 --seed 3 --out pack.h5 >/dev/null
"$bin/hf-train" rdf --data pack.h5 --trees 3 --max-depth 9 --seed 2 --out model.h5 >/dev/null
"$bin/hf-predict" --model model.h5 --data pack.h5 --out pred.h5 --labels labels.h5 \
  --segment-radius-mm 110 --filter-radius-mm 6 --filter-depth-gate-mm 8 >/dev/null
"$py" "$python_dir/walk_forest.py" --model model.h5 --data pack.h5 --labels labels.h5
PYTHONPATH=$python_dir "$py" - <<'PY'
import numpy as np
from handforge_files import read_pack, read_predictions
pack, pred = read_pack("pack.h5"), read_predictions("pred.h5")
assert len(pack["frame_id"]) == 12 == pred["joints_xyz_mm"].shape[0], (len(pack["frame_id"]), pred["joints_xyz_mm"].shape)
assert pack["frame_id"] == pred["frame_id"], "predictions name the pack's frames in order"
assert pack["sequence"] == pred["sequence"] and len(pack["sequence"]) == 12
assert pack["joint_names"] == pred["joint_names"] and len(pack["joint_names"]) == 21, pack["joint_names"]
assert all(isinstance(n, str) for n in pack["frame_id"] + pack["joint_names"])
import h5py
with h5py.File("model.h5", "r") as m:
    assert list(m["trees"].keys()) == ["0", "1", "2"], list(m["trees"].keys())
assert pack["depth_mm"].shape == (12, pack["camera"]["height_px"], pack["camera"]["width_px"])
assert pack["camera"]["name"] == "icvl" and abs(pack["camera"]["fx_px"] - 240.99) < 1e-9
assert np.isfinite(pred["joints_xyz_mm"][pred["joints_valid"]]).all()
print("readers: 12 frames, ids and shapes agree")
PY
