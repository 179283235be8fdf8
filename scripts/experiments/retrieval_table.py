#!/usr/bin/python3
"""The tables of scripts/experiments/retrieval.sh from its outputs in OUT_DIR: the ablation (mean joint
error, median, share of frames within 20 mm mean error, query time and queries/s on one thread) and the recovery
after the hand comes back into view.

A frame is in view when its ground-truth part image holds a hand pixel (parts 0..15 of
datasets/hand_parts.hpp, labeling/README.md: how the sequence generator marks an exit). A return is
the first in-view frame after out-of-view frames within one sequence; the frames to recover are those
from it until the per-frame mean joint error is within 1.5 x the method's median over in-view frames
(or the sequence ends)."""
import csv, json, math, os, statistics, sys

import h5py
import numpy as np

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "python"))
from handforge_files import read_names  # packs of format version 1 (joined bytes) and 2 (string arrays)

out = sys.argv[1]
stages = ["kdtree", "chamfer", "blend", "refine", "refine_smooth"]
summary = json.load(open(os.path.join(out, "eval", "summary.json")))
db = json.load(open(os.path.join(out, "db.json")))

with h5py.File(os.path.join(out, "seq_test.h5"), "r") as f:
    parts = f["parts"]
    in_view = np.array([bool(np.any(parts[i] < 16)) for i in range(parts.shape[0])])
    sequences = read_names(f["sequence"])

def per_frame(stage):
    rows = list(csv.DictReader(open(os.path.join(out, "eval", f"per_frame_error_{stage}.csv"))))
    return [float(r["mean_error_mm"]) if r["mean_error_mm"] not in ("", "nan") else math.inf for r in rows]

print(f"database: {db['kept']} entries ({db['small']} small), built in {db['total_seconds']:.0f} s "
      f"(render {db['render_seconds']:.0f} s, farthest-point {db['select_seconds']:.0f} s, PCA {db['pca_seconds']:.0f} s), "
      f"{db['bytes'] / 1e6:.1f} MB on disk; query set: {len(in_view)} frames, {int(in_view.sum())} with the hand in view\n")
load = [open(os.path.join(out, n)).read().strip() for n in ("load_before.txt", "load_after.txt")]
print(f"load average (1, 5, 15 min) before the queries {load[0]}, after {load[1]} (a shared 2-core machine)\n")
print("| stage | mean error (mm) | median (mm) | frames with mean error ≤ 20 mm | query time (ms, 1 thread) | queries/s |")
print("| --- | --- | --- | --- | --- | --- |")
recovery = {}
for s in stages:
    p = json.load(open(os.path.join(out, f"pred_{s}.json")))
    q_ms = p["retrieval_query_us"] / p["frames"] / 1000
    err = per_frame(s)
    inside = [e for e, v in zip(err, in_view) if v and math.isfinite(e)]
    med = statistics.median(inside)
    within = sum(1 for e, v in zip(err, in_view) if v and e <= 20) / max(1, int(in_view.sum()))
    print(f"| {s} | {statistics.mean(inside):.1f} | {med:.1f} | {100 * within:.1f} % | {q_ms:.2f} | {1000 / q_ms:.0f} |")
    frames = []
    for i in range(1, len(err)):
        if in_view[i] and not in_view[i - 1] and sequences[i] == sequences[i - 1]:
            k = i
            while k < len(err) and sequences[k] == sequences[i] and not err[k] <= 1.5 * med:
                k += 1
            frames.append(k - i)
    recovery[s] = frames
print()
print("| stage | returns | frames to recover (mean) | max | recovered on the first frame |")
print("| --- | --- | --- | --- | --- |")
for s in stages:
    fr = recovery[s]
    if fr:
        print(f"| {s} | {len(fr)} | {statistics.mean(fr):.2f} | {max(fr)} | {sum(1 for x in fr if x == 0)} of {len(fr)} |")
    else:
        print(f"| {s} | 0 | - | - | - |")
