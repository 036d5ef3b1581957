#!/usr/bin/env python3
"""Draws docs/perf-scale.svg from the output of bench/scale_run.sh (hand-written SVG, no deps):
time and peak memory against cells, log-log, for the square maps; the 1500x650 map as a marker."""
import math
import sys


def load(path):
    rows = []
    for line in open(path):
        f = line.split()
        if not f or f[0] != "w":
            continue
        rows.append(dict(zip(f[0::2], f[1::2])))
    return rows


def panel(x0, y0, w, h, title, ylabel, series, xs_all, ys_all, ref=None):
    lx = [math.log10(v) for v in xs_all]
    ly = [math.log10(v) for v in ys_all if v > 0]
    xmin, xmax = math.floor(min(lx)), math.ceil(max(lx))
    ymin, ymax = math.floor(min(ly)), math.ceil(max(ly))
    if ref is not None:
        ymax = max(ymax, math.ceil(math.log10(ref[0]) + 1e-9))
    def X(v):
        return x0 + (math.log10(v) - xmin) / (xmax - xmin) * w
    def Y(v):
        return y0 + h - (math.log10(v) - ymin) / (ymax - ymin) * h
    s = [f'<text x="{x0 + w / 2}" y="{y0 - 12}" text-anchor="middle" font-size="14" font-weight="bold">{title}</text>',
         f'<rect x="{x0}" y="{y0}" width="{w}" height="{h}" fill="none" stroke="#333"/>']
    for e in range(xmin, xmax + 1):
        s.append(f'<line x1="{X(10**e):.1f}" y1="{y0}" x2="{X(10**e):.1f}" y2="{y0 + h}" stroke="#ddd"/>')
        s.append(f'<text x="{X(10**e):.1f}" y="{y0 + h + 16}" text-anchor="middle" font-size="11">1e{e}</text>')
    for e in range(ymin, ymax + 1):
        s.append(f'<line x1="{x0}" y1="{Y(10**e):.1f}" x2="{x0 + w}" y2="{Y(10**e):.1f}" stroke="#ddd"/>')
        s.append(f'<text x="{x0 - 6}" y="{Y(10**e) + 4:.1f}" text-anchor="end" font-size="11">{10**e:g}</text>')
    s.append(f'<text x="{x0 + w / 2}" y="{y0 + h + 34}" text-anchor="middle" font-size="12">cells</text>')
    s.append(f'<text x="{x0 - 48}" y="{y0 + h / 2}" text-anchor="middle" font-size="12" '
             f'transform="rotate(-90 {x0 - 48} {y0 + h / 2})">{ylabel}</text>')
    if ref is not None:
        s.append(f'<line x1="{x0}" y1="{Y(ref[0]):.1f}" x2="{x0 + w}" y2="{Y(ref[0]):.1f}" stroke="#c00" stroke-dasharray="5,4"/>')
        s.append(f'<text x="{x0 + 6}" y="{Y(ref[0]) - 5:.1f}" font-size="11" fill="#c00">{ref[1]}</text>')
    ly0 = y0 + 14
    for name, color, pts, extra in series:
        sq = [p for p in pts if not p[2]]
        if len(sq) > 1:
            d = " ".join(f"{X(a):.1f},{Y(b):.1f}" for a, b, _ in sq)
            s.append(f'<polyline points="{d}" fill="none" stroke="{color}" stroke-width="1.5"/>')
        for a, b, odd in pts:
            if odd:
                s.append(f'<rect x="{X(a) - 4:.1f}" y="{Y(b) - 4:.1f}" width="8" height="8" fill="none" stroke="{color}" stroke-width="1.5"/>')
            else:
                s.append(f'<circle cx="{X(a):.1f}" cy="{Y(b):.1f}" r="3.5" fill="{color}"/>')
        s.append(f'<circle cx="{x0 + w - 180}" cy="{ly0 - 4}" r="3.5" fill="{color}"/>'
                 f'<text x="{x0 + w - 172}" y="{ly0}" font-size="11">{name}</text>')
        ly0 += 16
    s.append(f'<rect x="{x0 + w - 184}" y="{ly0 - 8}" width="8" height="8" fill="none" stroke="#555"/>'
             f'<text x="{x0 + w - 172}" y="{ly0}" font-size="11">1500x650 map</text>')
    return s


def main():
    rows = load(sys.argv[1])
    def pts(world, key):
        out = []
        for r in rows:
            if r["world"] == str(world) and r["status"] == "reached":
                out.append((float(r["cells"]), float(r[key]), r["w"] != r["h"]))
        return out
    cells = [float(r["cells"]) for r in rows]
    t_search = pts(0, "search_ms")
    t_field = [(a, b, o) for (a, b, o) in pts(1, "field_ms")]
    m0, m1 = pts(0, "peak_mb"), pts(1, "peak_mb")
    W, H = 980, 430
    svg = [f'<svg xmlns="http://www.w3.org/2000/svg" width="{W}" height="{H}" font-family="sans-serif">',
           f'<rect width="{W}" height="{H}" fill="white"/>',
           '<text x="490" y="22" text-anchor="middle" font-size="15">fieldstar: 8-connected A*, corner to corner, '
           '25% random obstacles (log-log; 2-core AMD EPYC, loaded)</text>']
    svg += panel(80, 60, 360, 300, "time [ms]", "ms",
                 [("A* search", "#1f77b4", t_search, None), ("distance field build", "#2ca02c", t_field, None)],
                 cells, [p[1] for p in t_search + t_field])
    svg += panel(580, 60, 360, 300, "peak memory [MB]", "MB (ru_maxrss)",
                 [("A* only", "#1f77b4", m0, None), ("World + A* (as plan)", "#d62728", m1, None)],
                 cells, [p[1] for p in m0 + m1], ref=(400, "400 MB target (4096^2)"))
    svg.append('</svg>')
    open(sys.argv[2], "w").write("\n".join(svg) + "\n")


if __name__ == "__main__":
    main()
