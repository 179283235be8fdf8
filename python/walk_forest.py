#!/usr/bin/env python3
"""Labels the frames of a pack with a hand-part forest file in numpy, as `hf-predict` does.

  walk_forest.py --model rdf.h5 --data pack.h5 [--labels labels.h5] [--frames N]

With --labels (a pack written by `hf-predict --model rdf.h5 --data pack.h5 --labels labels.h5`),
compares every pixel's label with hf-predict's and exits 1 on any difference. The segmentation
radius and the posterior filter are taken from that pack's recorded configuration (else from the
model's inference settings). A random pixel subset (--max-pixels) is not reproduced here.
"""
import argparse
import json
import sys

import numpy as np

from handforge_files import HandPartForest, label_frame, read_pack


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--model", required=True)
    ap.add_argument("--data", required=True)
    ap.add_argument("--labels", help="hf-predict's --labels pack to compare with")
    ap.add_argument("--frames", type=int, default=0, help="first N frames only (0 = all)")
    a = ap.parse_args()
    if a.frames < 0:
        sys.exit("walk_forest.py: --frames must be >= 0")

    forest = HandPartForest(a.model)
    pack = read_pack(a.data)
    inference = forest.parameters["inference"]
    settings = {"segment_radius_mm": forest.parameters["pixels"]["segment_radius_mm"],
                "filter_radius_mm": inference["posterior_filter_radius_mm"],
                "filter_gate_mm": inference["posterior_filter_depth_gate_mm"], "max_pixels": 0}
    reference = None
    if a.labels:
        reference = read_pack(a.labels)
        config = json.loads(reference["file"].attrs["config"])
        segmentation = config["segmentation"]
        if segmentation["strategy"] not in ("all-valid", "joint-radius"):
            sys.exit(f"walk_forest.py: {a.labels} was made with --segmentation {segmentation['strategy']}, "
                     "which this example does not reproduce (all-valid and joint-radius only)")
        settings.update(segment_radius_mm=segmentation.get("radius_mm", 0.0), max_pixels=config["max_pixels"],
                        filter_radius_mm=config["posterior_filter"]["radius_mm"],
                        filter_gate_mm=config["posterior_filter"]["depth_gate_mm"])
    if settings["max_pixels"] > 0:
        sys.exit(f"walk_forest.py: {a.labels} was made with --max-pixels {settings['max_pixels']} (a random subset)")

    n = len(pack["frame_id"]) if a.frames == 0 else min(a.frames, len(pack["frame_id"]))
    differing = 0
    counts = np.zeros(len(forest.class_names) + 1, dtype=np.int64)
    for i in range(n):
        labels, _ = label_frame(forest, pack["depth_mm"][i], pack["camera"], pack["joints_xyz_mm"][i],
                                pack["joints_valid"][i], settings["segment_radius_mm"], settings["filter_radius_mm"],
                                settings["filter_gate_mm"])
        counts += np.bincount(np.minimum(labels.ravel(), len(forest.class_names)), minlength=len(counts))
        if reference is not None:
            differing += int((labels != reference["parts"][i]).sum())
    print(f"frames {n} model v{forest.version} trees {len(forest.trees)} settings {json.dumps(settings)}")
    print("pixels per label: " + ", ".join(f"{name} {counts[c]}" for c, name in enumerate(forest.class_names) if counts[c]))
    if reference is not None:
        print(f"pixels differing from hf-predict: {differing}")
        return 1 if differing else 0
    return 0


if __name__ == "__main__":
    sys.exit(main())
