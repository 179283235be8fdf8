#!/usr/bin/python3
"""The per-frame error plot of the retrieval ablation (models/retrieval/README.md) as one small SVG,
from hf-eval's per-frame CSVs, without plotting libraries:
  retrieval_plot.py OUT.svg "TITLE=EVAL_DIR[@FIRST:LAST]" ...
one panel per argument (EVAL_DIR holds per_frame_error_<stage>.csv for the stages kdtree, chamfer,
blend, refine; FIRST:LAST picks a frame range), one line per stage: the frame's mean joint error
(mm) against the frame index; a frame without a prediction (the hand out of view) breaks the line;
thin vertical lines mark where the sequence changes."""
import csv, math, os, sys

STAGES = [("kdtree", "kd-tree alone", "#999999"), ("chamfer", "+ chamfer", "#1f77b4"),
          ("blend", "+ clustering, blending", "#2ca02c"), ("refine", "+ refinement", "#d62728")]
W, PANEL_H, LEFT, RIGHT, TOP, GAP = 960, 220, 48, 12, 28, 44


def read(eval_dir, stage):
    rows = list(csv.DictReader(open(os.path.join(eval_dir, f"per_frame_error_{stage}.csv"))))
    err = [float(r["mean_error_mm"]) if r["mean_error_mm"] not in ("", "nan") else math.nan for r in rows]
    return err, [r["sequence"] for r in rows]


def main():
    out, panels = sys.argv[1], sys.argv[2:]
    if not panels:
        sys.exit("usage: retrieval_plot.py OUT.svg TITLE=EVAL_DIR[@FIRST:LAST] ...")
    height = TOP + len(panels) * (PANEL_H + GAP) + 10
    svg = [f'<svg xmlns="http://www.w3.org/2000/svg" width="{W}" height="{height}" font-family="sans-serif" font-size="11">',
           f'<rect width="{W}" height="{height}" fill="white"/>']
    x0 = LEFT
    for k, (_, label, colour) in enumerate(STAGES):
        svg.append(f'<line x1="{x0}" y1="12" x2="{x0 + 18}" y2="12" stroke="{colour}" stroke-width="2"/>'
                   f'<text x="{x0 + 22}" y="16">{label}</text>')
        x0 += 40 + 7 * len(label)
    for p, spec in enumerate(panels):
        title, rest = spec.split("=", 1)
        eval_dir, first, last = rest, 0, None
        if "@" in rest:
            eval_dir, rng = rest.rsplit("@", 1)
            first, last = (int(v) for v in rng.split(":"))
        series = {s: read(eval_dir, s) for s, _, _ in STAGES}
        n = len(series["kdtree"][0])
        last = n if last is None else min(last, n)
        top = TOP + p * (PANEL_H + GAP) + 16
        finite = [e for s in series for e in series[s][0][first:last] if math.isfinite(e)]
        ymax = max(10.0, 10 * math.ceil(max(finite) / 10)) if finite else 10.0
        ymax = min(ymax, 100.0)
        sx = lambda i: LEFT + (i - first) * (W - LEFT - RIGHT) / max(1, last - first - 1)
        sy = lambda e: top + PANEL_H - min(e, ymax) / ymax * PANEL_H
        svg.append(f'<text x="{LEFT}" y="{top - 5}" font-weight="bold">{title}</text>')
        svg.append(f'<rect x="{LEFT}" y="{top}" width="{W - LEFT - RIGHT}" height="{PANEL_H}" fill="none" stroke="#444"/>')
        for t in range(0, int(ymax) + 1, 10 if ymax <= 60 else 20):
            svg.append(f'<line x1="{LEFT - 3}" y1="{sy(t):.0f}" x2="{W - RIGHT}" y2="{sy(t):.0f}" stroke="#eee"/>'
                       f'<text x="{LEFT - 6}" y="{sy(t) + 4:.0f}" text-anchor="end">{t}</text>')
        seqs = series["kdtree"][1]
        for i in range(first + 1, last):
            if seqs[i] != seqs[i - 1]:
                svg.append(f'<line x1="{sx(i):.0f}" y1="{top}" x2="{sx(i):.0f}" y2="{top + PANEL_H}" stroke="#bbb" stroke-dasharray="3,3"/>')
        step = max(1, (last - first) // 6)
        for i in range(first, last, step):
            svg.append(f'<text x="{sx(i):.0f}" y="{top + PANEL_H + 14}" text-anchor="middle">{i}</text>')
        svg.append(f'<text x="{W // 2}" y="{top + PANEL_H + 28}" text-anchor="middle">frame</text>')
        svg.append(f'<text x="12" y="{top + PANEL_H // 2}" transform="rotate(-90 12 {top + PANEL_H // 2})" text-anchor="middle">mean joint error (mm)</text>')
        for s, _, colour in STAGES:
            err = series[s][0]
            runs, cur = [], []
            for i in range(first, last):
                if math.isfinite(err[i]) and (not cur or seqs[i] == seqs[i - 1]):
                    cur.append(f"{sx(i):.0f},{sy(err[i]):.0f}")
                else:
                    if len(cur) > 1: runs.append(cur)
                    cur = [f"{sx(i):.0f},{sy(err[i]):.0f}"] if math.isfinite(err[i]) else []
            if len(cur) > 1: runs.append(cur)
            for r in runs:
                svg.append(f'<polyline fill="none" stroke="{colour}" stroke-width="1" points="{" ".join(r)}"/>')
    svg.append("</svg>")
    with open(out + ".tmp", "w") as f:
        f.write("\n".join(svg) + "\n")
    os.replace(out + ".tmp", out)


if __name__ == "__main__":
    main()
