#!/usr/bin/env python3
"""The guided-optimisation paper's Fig. 17 from `hf-predict bench-rer --json` outputs: per frame, the
mean joint error of CDO alone and of CDO + RER (top), and their cumulative moving averages, the mean
over the scored frames so far (bottom). Frames where CDO saw no hand are gaps in the per-frame
curves; a dashed line marks where a sequence starts (the tracker is reset there). Standard library only; writes one SVG.

    fig17_svg.py BENCH.json OUT.svg [--title TEXT]
"""
import argparse
import json
import math
import sys

W, H = 760, 520            # canvas, px
LEFT, RIGHT = 62, 18       # plot margins, px
PANELS = [(40, 240), (300, 470)]  # (top, bottom) px of the two panels; the legend between them
COLOURS = {"CDO": "#d62728", "CDO + RER": "#1f77b4"}


def load(path):
    with open(path) as f:
        r = json.load(f)
    need = ["per_frame_cdo_error_mm", "per_frame_rer_error_mm", "per_frame_index", "frames"]
    missing = [k for k in need if k not in r]
    if missing:
        sys.exit(f"{path}: not a bench-rer JSON with per-frame indices (missing {', '.join(missing)})")
    cdo, rer, idx = r["per_frame_cdo_error_mm"], r["per_frame_rer_error_mm"], r["per_frame_index"]
    if not (len(cdo) == len(rer) == len(idx)) or not idx:
        sys.exit(f"{path}: per-frame arrays of different lengths or empty")
    for v in cdo + rer:
        if not (isinstance(v, (int, float)) and math.isfinite(v) and 0 <= v < 1e4):
            sys.exit(f"{path}: a per-frame error is not a finite distance in mm: {v}")
    return r, cdo, rer, idx


def cma(values):
    out, s = [], 0.0
    for i, v in enumerate(values, 1):
        s += v
        out.append(s / i)
    return out


def nice_step(span, ticks=5):
    raw = span / ticks
    mag = 10 ** math.floor(math.log10(raw))
    return next(m * mag for m in (1, 2, 5, 10) if m * mag >= raw)


def panel(out, top, bottom, frames, series, ymax, ylabel, starts, gaps=True, names=True):
    x0, x1 = LEFT, W - RIGHT
    sx = lambda i: x0 + (x1 - x0) * i / max(1, frames - 1)
    sy = lambda v: bottom - (bottom - top) * min(v, ymax) / ymax
    out.append(f'<rect x="{x0}" y="{top}" width="{x1 - x0}" height="{bottom - top}" fill="none" stroke="#444"/>')
    step = nice_step(ymax)
    v = 0.0
    while v <= ymax + 1e-9:
        y = sy(v)
        out.append(f'<line x1="{x0}" y1="{y:.1f}" x2="{x1}" y2="{y:.1f}" stroke="#ddd"/>')
        out.append(f'<text x="{x0 - 6}" y="{y + 4:.1f}" text-anchor="end">{v:g}</text>')
        v += step
    xstep = nice_step(frames, 8)
    i = 0
    while i < frames:
        out.append(f'<text x="{sx(i):.1f}" y="{bottom + 16}" text-anchor="middle">{i}</text>')
        i += xstep
    for name, first in starts:
        x = sx(first)
        out.append(f'<line x1="{x:.1f}" y1="{top}" x2="{x:.1f}" y2="{bottom}" stroke="#888" stroke-dasharray="4 3"/>')
        if names:
            out.append(f'<text x="{x + 3:.1f}" y="{top + 12}" fill="#666">{name}</text>')
    for label, (idx, values) in series.items():
        # One polyline per run of consecutive frames (no-hand frames are gaps).
        runs, run, last = [], [], None
        for i, v in zip(idx, values):
            if gaps and last is not None and i != last + 1:
                runs.append(run)
                run = []
            run.append(f"{sx(i):.1f},{sy(v):.1f}")
            last = i
        runs.append(run)
        for run in runs:
            if len(run) == 1:
                x, y = run[0].split(",")
                out.append(f'<circle cx="{x}" cy="{y}" r="1.2" fill="{COLOURS[label]}"/>')
            else:
                out.append(f'<polyline fill="none" stroke="{COLOURS[label]}" stroke-width="1.1" points="{" ".join(run)}"/>')
    out.append(f'<text transform="translate(16,{(top + bottom) / 2}) rotate(-90)" text-anchor="middle">{ylabel}</text>')


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("bench_json")
    ap.add_argument("out_svg")
    ap.add_argument("--title", default="")
    a = ap.parse_args()
    if a.out_svg == a.bench_json:
        sys.exit("fig17_svg.py: the output must not be the input")
    r, cdo, rer, idx = load(a.bench_json)
    frames = int(r["frames"])
    starts = [(s["sequence"], int(s["frame"])) for s in r.get("sequence_starts", [])]
    if len(starts) > 12:  # many short sequences: lines only, no names
        starts = [("", f) for _, f in starts]
    cma_cdo, cma_rer = cma(cdo), cma(rer)
    ymax1 = nice_step(max(cdo + rer), 1) * math.ceil(max(cdo + rer) / nice_step(max(cdo + rer), 1))
    ymax2 = 1.15 * max(cma_cdo + cma_rer)
    out = [f'<svg xmlns="http://www.w3.org/2000/svg" width="{W}" height="{H}" viewBox="0 0 {W} {H}" '
           f'font-family="sans-serif" font-size="11">', f'<rect width="{W}" height="{H}" fill="white"/>']
    title = a.title or f"{r.get('data', {}).get('packs', [{}])[0].get('path', a.bench_json)}"
    out.append(f'<text x="{W / 2}" y="18" text-anchor="middle" font-size="13">{title}</text>')
    panel(out, *PANELS[0], frames, {"CDO": (idx, cdo), "CDO + RER": (idx, rer)}, ymax1, "mean joint error per frame (mm)", starts)
    panel(out, *PANELS[1], frames, {"CDO": (idx, cma_cdo), "CDO + RER": (idx, cma_rer)}, ymax2, "cumulative mean (mm)", starts,
          gaps=False, names=False)
    out.append(f'<text x="{W / 2}" y="{H - 10}" text-anchor="middle">frame</text>')
    # Legend on one line between the panels: the final means and the frames made worse.
    worse = sum(b > a_ for a_, b in zip(cdo, rer))
    x, y = LEFT, PANELS[0][1] + 42
    for label, value in [("CDO", cma_cdo[-1]), ("CDO + RER", cma_rer[-1])]:
        out.append(f'<line x1="{x}" y1="{y - 4}" x2="{x + 18}" y2="{y - 4}" stroke="{COLOURS[label]}" stroke-width="2"/>')
        out.append(f'<text x="{x + 24}" y="{y}">{label} {value:.2f} mm</text>')
        x += 140
    no_hand = frames - len(idx)
    x += 35
    out.append(f'<text x="{x}" y="{y}">RER {100 * (cma_rer[-1] / cma_cdo[-1] - 1):+.1f} %, worse on {worse} of {len(idx)} frames'
               f'{f"; {no_hand} with no hand: gaps" if no_hand else ""}</text>')
    out.append("</svg>")
    tmp = a.out_svg + ".tmp"
    with open(tmp, "w") as f:
        f.write("\n".join(out) + "\n")
    import os
    os.replace(tmp, a.out_svg)


if __name__ == "__main__":
    main()
