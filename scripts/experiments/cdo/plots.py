#!/usr/bin/env python3
"""Plots and tables of scripts/experiments/cdo/run.sh from hf-eval's per-frame CSVs (standard library
only, SVG written by hand): per-frame mean joint error and cumulative mean error (CMA) of CDO and the
mean-shift peer over the synthetic sequences (paper Fig. 11), and the recovery after the forced
failure (paper Fig. 13): per sequence, frames from the failure until the error is back within
RECOVERY_MARGIN_MM of the undisturbed tracker's on the same frame.
  plots.py EVAL_DIR FAILURE_FRAME [DOCS_DIR]"""
import csv
import os
import sys

RECOVERY_MARGIN_MM = 5.0
COLOURS = {"CDO": "#1f77b4", "MeanShift": "#d62728", "CDOnolost": "#1f77b4", "CDOfail90": "#2ca02c", "CDOfail30": "#9467bd",
           "CDOnolostfail90": "#2ca02c", "CDOnolostfail30": "#9467bd"}


def read(eval_dir, name):
    rows = list(csv.DictReader(open(os.path.join(eval_dir, f"per_frame_error_{name}.csv"))))
    # hf-eval writes inf for a frame without a prediction (CDO's "no hand").
    ok = lambda v: v not in ("", "inf")
    err = [float(r["mean_error_mm"]) if ok(r["mean_error_mm"]) else None for r in rows]
    cma = [float(r["cumulative_mean_error_mm"]) if ok(r["cumulative_mean_error_mm"]) else None for r in rows]
    return [r["sequence"] for r in rows], err, cma


def svg_plot(path, title, series, y_label, x_label="frame", marks=(), y_max=None):
    """series: list of (name, [y or None]); a None breaks the line. marks: x positions of dashed lines."""
    w, h, left, right, top, bottom = 760, 300, 55, 130, 30, 40
    n = max(len(ys) for _, ys in series)
    ys_all = [y for _, ys in series for y in ys if y is not None]
    y_top = y_max or max(ys_all) * 1.05
    sx = lambda x: left + (w - left - right) * x / max(1, n - 1)
    sy = lambda y: top + (h - top - bottom) * (1 - min(y, y_top) / y_top)
    out = [f'<svg xmlns="http://www.w3.org/2000/svg" width="{w}" height="{h}" font-family="sans-serif" font-size="11">',
           f'<rect width="{w}" height="{h}" fill="white"/>',
           f'<text x="{left}" y="18" font-size="13">{title}</text>']
    for k in range(6):
        y = y_top * k / 5
        out.append(f'<line x1="{left}" x2="{w - right}" y1="{sy(y):.1f}" y2="{sy(y):.1f}" stroke="#ddd"/>')
        out.append(f'<text x="{left - 5}" y="{sy(y) + 4:.1f}" text-anchor="end">{y:.0f}</text>')
    for m in marks:
        out.append(f'<line x1="{sx(m):.1f}" x2="{sx(m):.1f}" y1="{top}" y2="{h - bottom}" stroke="#999" stroke-dasharray="3,3"/>')
    out.append(f'<text x="{(left + w - right) / 2}" y="{h - 8}" text-anchor="middle">{x_label}</text>')
    out.append(f'<text x="14" y="{(top + h - bottom) / 2}" transform="rotate(-90 14 {(top + h - bottom) / 2})" '
               f'text-anchor="middle">{y_label}</text>')
    for k in range(0, n, max(1, n // 6)):
        out.append(f'<text x="{sx(k):.1f}" y="{h - bottom + 14}" text-anchor="middle">{k}</text>')
    for i, (name, ys) in enumerate(series):
        colour = COLOURS.get(name, "#333")
        runs, cur = [], []
        for x, y in enumerate(ys):
            if y is None:
                if cur: runs.append(cur)
                cur = []
            else:
                cur.append(f"{sx(x):.1f},{sy(y):.1f}")
        if cur: runs.append(cur)
        for r in runs:
            out.append(f'<polyline fill="none" stroke="{colour}" stroke-width="1.2" points="{" ".join(r)}"/>')
        out.append(f'<line x1="{w - right + 10}" x2="{w - right + 30}" y1="{top + 10 + 16 * i}" y2="{top + 10 + 16 * i}" '
                   f'stroke="{colour}" stroke-width="2"/>')
        out.append(f'<text x="{w - right + 35}" y="{top + 14 + 16 * i}">{name}</text>')
    out.append("</svg>")
    open(path, "w").write("\n".join(out) + "\n")


def mean(v):
    v = [x for x in v if x is not None]
    return sum(v) / len(v) if v else float("nan")


def main():
    eval_dir, failure_frame = sys.argv[1], int(sys.argv[2])
    docs = sys.argv[3] if len(sys.argv) > 3 else eval_dir
    os.makedirs(docs, exist_ok=True)
    seq, cdo, cdo_cma = read(eval_dir, "CDO")
    _, ms, ms_cma = read(eval_dir, "MeanShift")
    starts = [i for i in range(len(seq)) if i == 0 or seq[i] != seq[i - 1]]
    both = [i for i in range(len(seq)) if cdo[i] is not None and ms[i] is not None]
    print(f"frames {len(seq)}, sequences {len(starts)}, frames where both predict {len(both)}")
    print(f"mean error on those frames: CDO {mean([cdo[i] for i in both]):.2f} mm, mean shift {mean([ms[i] for i in both]):.2f} mm")
    print(f"final CMA (hf-eval, each method's scored frames): CDO {[c for c in cdo_cma if c is not None][-1]:.2f} mm, "
          f"mean shift {[c for c in ms_cma if c is not None][-1]:.2f} mm")
    svg_plot(os.path.join(docs, "cdo_sequences_per_frame.svg"), "Per-frame mean joint error, synthetic sequences (seed 2)",
             [("CDO", cdo), ("MeanShift", ms)], "mean joint error (mm)", marks=starts[1:], y_max=80)
    svg_plot(os.path.join(docs, "cdo_sequences_cma.svg"), "Cumulative mean error (CMA), synthetic sequences (seed 2)",
             [("CDO", cdo_cma), ("MeanShift", ms_cma)], "cumulative mean error (mm)", marks=starts[1:])
    for base, name, roll in (("CDO", "CDOfail90", 90), ("CDO", "CDOfail30", 30), ("CDOnolost", "CDOnolostfail90", 90),
                             ("CDOnolost", "CDOnolostfail30", 30)):
        if not os.path.exists(os.path.join(eval_dir, f"per_frame_error_{name}.csv")):
            continue
        _, undisturbed, _ = read(eval_dir, base)
        _, fail, _ = read(eval_dir, name)
        recovered = []
        for s0 in starts:
            f0 = s0 + failure_frame
            end = min([s for s in starts if s > s0] + [len(seq)])
            if f0 >= end:
                continue
            frames = None
            for k in range(f0, end):
                if fail[k] is not None and undisturbed[k] is not None and fail[k] <= undisturbed[k] + RECOVERY_MARGIN_MM:
                    frames = k - f0
                    break
            peak = max([fail[k] for k in range(f0, min(end, f0 + 30)) if fail[k] is not None] or [float("nan")])
            recovered.append((seq[s0], peak, frames))
        text = "; ".join(f"{s}: peak {e:.0f} mm, {'%d frames' % fr if fr is not None else 'not recovered'}" for s, e, fr in recovered)
        print(f"recovery {name} (roll {roll} deg) against {base}, within {RECOVERY_MARGIN_MM:.0f} mm: {text}")
        # Frames around the failure of every sequence, one after the other.
        window = []
        for s0 in starts:
            f0 = s0 + failure_frame
            window += list(range(max(s0, f0 - 10), min(f0 + 30, len(seq))))
        svg_plot(os.path.join(docs, f"cdo_recovery_{name}.svg"),
                 f"{base}: forced failure before frame {failure_frame} (hand turned {roll} deg), frames -10..+29 of each sequence",
                 [(base, [undisturbed[i] for i in window]), (name, [fail[i] for i in window])], "mean joint error (mm)",
                 x_label="frames (40 per sequence)", marks=[40 * k + 10 for k in range(len(starts))], y_max=120)


if __name__ == "__main__":
    main()
