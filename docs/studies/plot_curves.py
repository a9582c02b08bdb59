#!/usr/bin/env python3
"""Docs helper (not part of erythro): several runs' curve.csv as one SVG line plot.

    python3 docs/studies/plot_curves.py --x stretch_um --y force_pN --out fig.svg \
        --title "..." RUN_DIR:LABEL [RUN_DIR:LABEL ...]

Reads RUN_DIR/curve.csv (columns named with their units, as erythro writes them); standard
library only.
"""
import argparse
import csv
import os
import tempfile

COLOURS = ["#1f77b4", "#d62728", "#2ca02c", "#9467bd", "#ff7f0e", "#8c564b", "#17becf"]


def read(run, xcol, ycol):
    with open(os.path.join(run, "curve.csv"), newline="") as f:
        rows = list(csv.DictReader(f))
    pts = [(float(r[xcol]), float(r[ycol])) for r in rows if r.get(xcol) not in (None, "") and r.get(ycol) not in (None, "")]
    return pts


def nice_ticks(lo, hi, n=5):
    import math
    span = hi - lo if hi > lo else 1.0
    step = 10 ** math.floor(math.log10(span / n))
    for m in (1, 2, 5, 10):
        if span / (m * step) <= n:
            step *= m
            break
    t = math.ceil(lo / step) * step
    out = []
    while t <= hi + 1e-9 * span:
        out.append(t)
        t += step
    return out


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--x", required=True)
    ap.add_argument("--y", required=True)
    ap.add_argument("--out", required=True)
    ap.add_argument("--title", default="")
    ap.add_argument("--log-y", action="store_true")
    ap.add_argument("runs", nargs="+", help="RUN_DIR:LABEL")
    a = ap.parse_args()
    import math
    series = []
    for spec in a.runs:
        run, _, label = spec.partition(":")
        pts = read(run, a.x, a.y)
        if a.log_y:
            pts = [(x, math.log10(y)) for x, y in pts if y > 0]
        series.append((label or run, pts))
    xs = [p[0] for _, s in series for p in s]
    ys = [p[1] for _, s in series for p in s]
    x0, x1, y0, y1 = min(xs), max(xs), min(ys + [0.0]) if not a.log_y else min(ys), max(ys)
    W, H, L, R, T, B = 720, 460, 80, 180, 40, 60
    sx = lambda x: L + (x - x0) / (x1 - x0 or 1) * (W - L - R)
    sy = lambda y: H - B - (y - y0) / (y1 - y0 or 1) * (H - T - B)
    out = [f'<svg xmlns="http://www.w3.org/2000/svg" width="{W}" height="{H}" font-family="sans-serif" font-size="12">',
           f'<rect width="{W}" height="{H}" fill="white"/>',
           f'<text x="{W / 2}" y="22" text-anchor="middle" font-size="14">{a.title}</text>',
           f'<rect x="{L}" y="{T}" width="{W - L - R}" height="{H - T - B}" fill="none" stroke="#333"/>']
    for t in nice_ticks(x0, x1):
        out.append(f'<line x1="{sx(t):.1f}" y1="{H - B}" x2="{sx(t):.1f}" y2="{H - B + 5}" stroke="#333"/>'
                   f'<text x="{sx(t):.1f}" y="{H - B + 18}" text-anchor="middle">{t:g}</text>')
    for t in nice_ticks(y0, y1):
        lab = f"1e{t:g}" if a.log_y else f"{t:g}"
        out.append(f'<line x1="{L - 5}" y1="{sy(t):.1f}" x2="{L}" y2="{sy(t):.1f}" stroke="#333"/>'
                   f'<text x="{L - 8}" y="{sy(t) + 4:.1f}" text-anchor="end">{lab}</text>')
    out.append(f'<text x="{(L + W - R) / 2}" y="{H - 18}" text-anchor="middle">{a.x}</text>')
    out.append(f'<text x="18" y="{(T + H - B) / 2}" text-anchor="middle" transform="rotate(-90 18 {(T + H - B) / 2})">'
               f'{"log10 " if a.log_y else ""}{a.y}</text>')
    for k, (label, pts) in enumerate(series):
        c = COLOURS[k % len(COLOURS)]
        d = " ".join(f"{sx(x):.1f},{sy(y):.1f}" for x, y in pts)
        out.append(f'<polyline points="{d}" fill="none" stroke="{c}" stroke-width="2"/>')
        for x, y in pts:
            out.append(f'<circle cx="{sx(x):.1f}" cy="{sy(y):.1f}" r="2.5" fill="{c}"/>')
        ly = T + 16 + 18 * k
        out.append(f'<line x1="{W - R + 12}" y1="{ly - 4}" x2="{W - R + 36}" y2="{ly - 4}" stroke="{c}" stroke-width="2"/>'
                   f'<text x="{W - R + 42}" y="{ly}">{label}</text>')
    out.append("</svg>\n")
    fd, tmp = tempfile.mkstemp(dir=os.path.dirname(os.path.abspath(a.out)))
    with os.fdopen(fd, "w") as f:
        f.write("\n".join(out))
    os.replace(tmp, a.out)


if __name__ == "__main__":
    main()
