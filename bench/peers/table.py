#!/usr/bin/env python3
"""Combines the peer runners' outputs into the tables of bench/peers/run.

usage: table.py LABEL=FILE[,FILE...] ...

Labels: astar, astar-plan, jps, jps-plan (fieldstar natively: GridSearch alone / Planner::plan),
wasm-astar, wasm-jps (the same search compiled to WebAssembly), pf (PathFinding.js A*),
wh-astar, wh-jps (warthog). Several files for one label are rounds of the same runner: each map
takes the smallest per-query mean over them (the machine is shared; the minimum is the least
disturbed run). Missing labels leave their columns out. Exit 1 when a path length disagrees.
"""
import sys


def load(path):
    maps, lens = {}, {}
    with open(path) as fh:
        for line in fh:
            f = line.split()
            if not f:
                continue
            if f[0] == "map":
                kv = dict(zip(f[2::2], f[3::2]))
                maps[f[1]] = {"queries": int(kv["queries"]), "mean_ns": float(kv["mean_ns"]),
                              "expansions": int(kv["expansions"])}
            elif f[0] == "len":
                lens[(f[1], int(f[2]))] = float(f[3])
    return maps, lens


def load_rounds(paths):
    rounds = [load(p) for p in paths]
    maps = {}
    for m in rounds[0][0]:
        best = min(r[0][m]["mean_ns"] for r in rounds if m in r[0])
        maps[m] = dict(rounds[0][0][m], mean_ns=best, rounds=len(rounds))
    return maps, rounds[0][1]


def us(ns):
    return f"{ns / 1000.0:10.2f}"


def ratio(a, b):
    return f"{a / b:8.2f}" if b > 0 else f"{'-':>8}"


def table(title, cols, rows, names, data):
    """cols: (header, width, fn(map) -> str); rows: map names plus 'all'."""
    head = " ".join(f"{h:>{w}}" if i else f"{h:<{w}}" for i, (h, w, _) in enumerate(cols))
    print(title)
    print(head)
    print("-" * len(head))
    for m in rows:
        if m == "all":
            print("-" * len(head))
        print(" ".join(f"{fn(m):>{w}}" if i else f"{fn(m):<{w}}" for i, (h, w, fn) in enumerate(cols)))
    print()


def main():
    runs = {}
    for arg in sys.argv[1:]:
        label, _, files = arg.partition("=")
        runs[label] = load_rounds(files.split(","))
    if "astar" not in runs:
        print("table.py: the astar run is required", file=sys.stderr)
        return 2
    names = list(runs["astar"][0].keys())
    rounds = max(m["rounds"] for r in runs.values() for m in r[0].values())

    def total(label, m, key="mean_ns"):
        maps = runs[label][0]
        if m == "all":
            return sum(maps[n][key] * (maps[n]["queries"] if key == "mean_ns" else 1) for n in names)
        return maps[m][key] * (maps[m]["queries"] if key == "mean_ns" else 1)

    def queries(m):
        return sum(runs["astar"][0][n]["queries"] for n in names) if m == "all" else runs["astar"][0][m]["queries"]

    def mean(label, m):
        return total(label, m) / queries(m)

    def col_us(label):
        return (label, 10, lambda m: us(mean(label, m)))

    def col_ratio(header, a, b):
        return (header, 8, lambda m: ratio(mean(a, m), mean(b, m)))

    def col_nsexp(label):
        return ("ns/exp", 7, lambda m: f"{total(label, m) / total(label, m, 'expansions'):7.1f}")

    def col_exp(label):
        return ("exp/q", 9, lambda m: f"{total(label, m, 'expansions') / queries(m):9.0f}")

    rows = names + ["all"]
    base = [("map", 11, lambda m: m), ("queries", 7, lambda m: str(queries(m)))]
    for algo, title in (("astar", "A* (8-connected, octile, no corner cutting)"), ("jps", "JPS")):
        if algo not in runs:
            continue
        cols = base + [col_exp(algo)]
        wh = "wh-" + algo
        if wh in runs:
            cols += [("warthog us", 10, lambda m, wh=wh: us(mean(wh, m)))]
        cols += [("ours us", 10, lambda m, a=algo: us(mean(a, m)))]
        if wh in runs:
            cols += [col_ratio("ours/wh", algo, wh)]
        cols += [col_nsexp(algo)]
        plan = algo + "-plan"
        if plan in runs:
            cols += [("plan() us", 10, lambda m, p=plan: us(mean(p, m)))]
        if algo == "astar" and "pf" in runs and plan in runs:
            cols += [("PF.js us", 10, lambda m: us(mean("pf", m))), col_ratio("PF/plan", "pf", plan)]
        w = "wasm-" + algo
        if w in runs:
            cols += [("wasm us", 10, lambda m, w=w: us(mean(w, m))), col_ratio("wasm/nat", w, algo)]
        table(title, cols, rows, names, runs)

    print(f"per-query mean in microseconds, the smallest of {rounds} interleaved round(s); 'all' weights by queries.")
    print("ours us / warthog us: the search alone (GridSearch begin + run; warthog's own timer); plan() us: the")
    print("whole Planner::plan() (query check, search, path points, result), comparable with PathFinding.js's")
    print("findPath; ns/exp: ours us per expansion; ratios < 1 mean ours takes less time.")

    ref = runs["astar"][1]
    problems = []
    for label, (_, lens) in runs.items():
        tol_rel = 1e-5 if label.startswith("wh-") else 0.0  # warthog prints 6 significant digits
        for key, b in ref.items():
            a = lens.get(key)
            if a is None or abs(a - b) > max(1e-4, tol_rel * abs(b)):
                problems.append((label, key, a, b))
    if problems:
        print(f"path-length mismatches: {len(problems)} (runner, (map, query), length, astar length):")
        for p in problems[:20]:
            print("  ", p)
        return 1
    print(f"path lengths: all {len(ref)} queries agree across {', '.join(runs)} "
          f"(|diff| <= 1e-4; warthog: 1e-5 relative, it prints 6 digits)")
    return 0


if __name__ == "__main__":
    sys.exit(main())
