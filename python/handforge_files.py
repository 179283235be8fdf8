"""Reading handforge's HDF5 files with h5py and numpy only (Debian: python3-h5py, python3-numpy).

The layouts are specified in datasets/dataset_pack.hpp (packs), eval/predictions_format.md
(predictions) and models/forest/hand_parts/hand_part_forest_file.hpp (the hand-part forest); this
module is a reader of those pages, not of handforge's C++.
"""
import json

import h5py
import numpy as np


def _text(value):
    return value.decode() if isinstance(value, bytes) else str(value)


def _names(dataset):
    """/frame_id, /sequence, /joint_names: HDF5 string arrays (format version 2), or version 1's
    uint8 bytes of the strings joined by '\\n'."""
    if h5py.check_string_dtype(dataset.dtype) is not None:
        return list(dataset.asstr()[()])
    raw = bytes(np.asarray(dataset, dtype=np.uint8))
    return raw.decode().split("\n") if raw else []


def read_camera(attrs):
    """The camera attributes packs, predictions and models share (datasets/camera_hdf5.hpp)."""
    return {
        "name": _text(attrs["camera_name"]),
        "fx_px": float(attrs["camera_fx_px"]), "fy_px": float(attrs["camera_fy_px"]),
        "cx_px": float(attrs["camera_cx_px"]), "cy_px": float(attrs["camera_cy_px"]),
        "width_px": int(attrs["camera_width_px"]), "height_px": int(attrs["camera_height_px"]),
        "y_up": bool(attrs["camera_y_up"]),
    }


def read_pack(path):
    """A dataset pack as a dict of numpy arrays (frames stay on disk until indexed)."""
    f = h5py.File(path, "r")
    if _text(f.attrs["format"]) != "handforge-pack":
        raise ValueError(f"{path}: not a handforge pack (format {_text(f.attrs['format'])!r})")
    pack = {
        "file": f,
        "camera": read_camera(f.attrs),
        "joint_layout": _text(f.attrs["joint_layout"]),
        "depth_mm": f["depth_mm"],                    # uint16 [N, H, W], 0 = invalid
        "parts": f["parts"] if "parts" in f else None,  # uint8 [N, H, W], datasets/hand_parts.hpp
        "joints_xyz_mm": f["joints_xyz_mm"][...],     # float32 [N, J, 3]
        "joints_valid": f["joints_valid"][...].astype(bool),
        "frame_id": _names(f["frame_id"]),
        "sequence": _names(f["sequence"]),
        "joint_names": _names(f["joint_names"]) if "joint_names" in f else None,  # version 2
        "provenance": {k: _text(f.attrs[k]) for k in ("tool", "version", "git_revision") if k in f.attrs},
    }
    return pack


def read_predictions(path):
    f = h5py.File(path, "r")
    if _text(f.attrs["format"]) != "handforge-predictions":
        raise ValueError(f"{path}: not handforge predictions (format {_text(f.attrs['format'])!r})")
    return {
        "method": _text(f.attrs["method"]),
        "joint_layout": _text(f.attrs["joint_layout"]),
        "camera": read_camera(f.attrs),
        "joints_xyz_mm": f["joints_xyz_mm"][...],
        "joints_valid": f["joints_valid"][...].astype(bool),
        "frame_id": _names(f["frame_id"]),
        "sequence": _names(f["sequence"]),
        "joint_names": _names(f["joint_names"]) if "joint_names" in f else None,  # version 2
        "config": json.loads(_text(f.attrs["config"])),
    }


class HandPartForest:
    """The per-pixel hand-part forest file (kind "hand-part-rdf"), walked as hf-predict walks it."""

    def __init__(self, path):
        f = h5py.File(path, "r")
        if _text(f.attrs["kind"]) != "hand-part-rdf":
            raise ValueError(f"{path}: kind {_text(f.attrs['kind'])!r}, not a hand-part forest")
        self.version = int(f.attrs["format_version"])
        self.parameters = json.loads(_text(f.attrs["parameters"]))
        self.class_names = json.loads(_text(f.attrs["class_names"]))
        self.background_mm = np.uint16(self.parameters["feature"]["background_depth_mm"])
        self.leaf_posterior = f["leaf_posterior"][...].astype(np.float32)  # [L, C]
        self.training_camera = read_camera(f["training_camera"].attrs) if "training_camera" in f else None
        self.trees = []
        # Trees are groups named 0, 1, ..., T-1: take them by number, not in the file's name order.
        for t in range(int(f.attrs["tree_count"])):
            g = f["trees"][str(t)]
            self.trees.append({
                "root": int(g.attrs["root"]), "leaf_offset": int(g.attrs["leaf_offset"]),
                "left": g["left"][...].astype(np.int64), "right": g["right"][...].astype(np.int64),
                "threshold_mm": g["threshold_mm"][...].astype(np.float32),
                "offsets_px_m": g["offsets_px_m"][...].astype(np.float32),  # u_dx, u_dy, v_dx, v_dy
            })

    def probe_image(self, depth_mm, mask):
        """Depth read by the probes: whole mm of valid, segmented pixels; background elsewhere."""
        keep = (depth_mm > 0) & mask
        image = np.full(depth_mm.shape, self.background_mm, dtype=np.uint16)
        image[keep] = np.clip(np.floor(depth_mm[keep].astype(np.float64) + 0.5), 1, float(self.background_mm) - 1)
        return image

    def ratios(self, camera):
        """f_frame / f_train per axis, in float32 (1, 1 without a recorded training camera)."""
        if self.training_camera is None:
            return np.float32(1.0), np.float32(1.0)
        return (np.float32(camera["fx_px"] / self.training_camera["fx_px"]),
                np.float32(camera["fy_px"] / self.training_camera["fy_px"]))

    def posteriors(self, image, xs, ys, ratio_x=np.float32(1), ratio_y=np.float32(1)):
        """Eq. (4): the mean over trees of the leaf posteriors, summed in tree order, times 1/T."""
        h, w = image.shape
        bg = np.float32(self.background_mm)

        def at(px, py):
            inside = (px >= 0) & (py >= 0) & (px < w) & (py < h)
            out = np.full(px.shape, bg, dtype=np.float32)
            out[inside] = image[py[inside], px[inside]]
            return out

        def round_offset(v):  # models/forest/hand_parts/depth_difference_feature.hpp: round half up
            return (v + np.float32(65536.5)).astype(np.int64) - 65536

        base = np.float32(1000.0) / image[ys, xs].astype(np.float32)
        scale_x, scale_y = base * ratio_x, base * ratio_y
        out = np.zeros((len(xs), self.leaf_posterior.shape[1]), dtype=np.float32)
        for tree in self.trees:
            node = np.full(len(xs), tree["root"], dtype=np.int64)
            walking = node >= 0
            while walking.any():
                i = np.nonzero(walking)[0]
                n = node[i]
                o = tree["offsets_px_m"][n]
                a = at(xs[i] + round_offset(o[:, 0] * scale_x[i]), ys[i] + round_offset(o[:, 1] * scale_y[i]))
                b = at(xs[i] + round_offset(o[:, 2] * scale_x[i]), ys[i] + round_offset(o[:, 3] * scale_y[i]))
                go_left = (a - b) < tree["threshold_mm"][n]
                node[i] = np.where(go_left, tree["left"][n], tree["right"][n])
                walking = node >= 0
            out += self.leaf_posterior[tree["leaf_offset"] + (-1 - node)]
        return out * (np.float32(1.0) / np.float32(len(self.trees)))


def segment(depth_mm, camera, joints_xyz_mm, joints_valid, radius_mm):
    """models/forest/hand_parts/hand_segmentation.hpp: valid pixels, within radius_mm of the joints' centre."""
    valid = depth_mm > 0
    if radius_mm <= 0:
        return valid
    if not joints_valid.any():
        return np.zeros_like(valid)
    centre = np.zeros(3)
    for p in joints_xyz_mm[joints_valid].astype(np.float64):  # summed in joint order, as the C++
        centre += p
    centre /= joints_valid.sum()
    v, u = np.indices(depth_mm.shape)
    d = depth_mm.astype(np.float64)
    y = (camera["cy_px"] - v) * d / camera["fy_px"] if camera["y_up"] else (v - camera["cy_px"]) * d / camera["fy_px"]
    x = (u - camera["cx_px"]) * d / camera["fx_px"]
    r2 = (x - centre[0]) ** 2 + (y - centre[1]) ** 2 + (d - centre[2]) ** 2
    return valid & (r2 <= radius_mm * radius_mm)


def filter_posteriors(posterior, pixel, depth_mm, focal_px, radius_mm, gate_mm):
    """models/forest/hand_parts/posterior_filter.hpp: the depth-gated separable box filter."""
    h, w = depth_mm.shape
    depth = depth_mm.astype(np.float32).ravel()
    slot = np.full(h * w, -1, dtype=np.int64)
    slot[pixel] = np.arange(len(pixel))
    px, py = pixel % w, pixel // w
    d = depth[pixel]
    r = np.floor(radius_mm * focal_px / np.maximum(np.float32(1.0), d).astype(np.float64) + 0.5).astype(np.int64)
    gate = np.float32(gate_mm)

    def one_pass(values, along_rows):
        out = np.zeros_like(values)
        votes = np.zeros(len(pixel), dtype=np.int64)
        centre = px if along_rows else py
        limit = w if along_rows else h
        # Neighbours added in ascending image order, as the C++ loop adds them.
        for k in range(-int(r.max(initial=0)), int(r.max(initial=0)) + 1):
            c = centre + k
            ok = (np.abs(k) <= r) & (c >= 0) & (c < limit)
            q = (py * w + c if along_rows else c * w + px)[ok]
            j = slot[q]
            vote = (j >= 0) & ~(np.abs(depth[q] - d[ok]) > gate)
            rows = np.nonzero(ok)[0][vote]
            out[rows] += values[j[vote]]
            votes[rows] += 1
        return out * (np.float32(1.0) / votes.astype(np.float32))[:, None]

    return one_pass(one_pass(posterior, True), False)


BACKGROUND_LABEL = 17  # datasets/hand_parts.hpp


def label_frame(forest, depth_mm, camera, joints_xyz_mm, joints_valid, segment_radius_mm=0.0,
                filter_radius_mm=0.0, filter_gate_mm=15.0):
    """The part-label image hf-predict writes to its --labels pack (every hand pixel classified)."""
    mask = segment(depth_mm, camera, joints_xyz_mm, joints_valid, segment_radius_mm)
    image = forest.probe_image(depth_mm, mask)
    pixel = np.flatnonzero((mask & (depth_mm > 0)).ravel())
    w = depth_mm.shape[1]
    xs, ys = pixel % w, pixel // w
    posterior = forest.posteriors(image, xs, ys, *forest.ratios(camera))
    decided = posterior
    if filter_radius_mm > 0 and len(pixel):
        decided = filter_posteriors(posterior, pixel, depth_mm, camera["fx_px"], filter_radius_mm, filter_gate_mm)
    labels = np.full(depth_mm.size, BACKGROUND_LABEL, dtype=np.uint8)
    labels[pixel] = np.argmax(decided, axis=1).astype(np.uint8)  # first maximum, as std::max_element
    return labels.reshape(depth_mm.shape), posterior
