#!/usr/bin/env python3
"""Combines the outputs of the three peer runners into one table (bench/peers/run).

usage: table.py PATHFINDING_JS.txt NATIVE.txt WASM.txt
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
                              "passes": int(kv["passes"]), "expansions": int(kv["expansions"]),
                              "fail": int(kv["status_fail"])}
            elif f[0] == "len":
                lens[(f[1], int(f[2]))] = float(f[3])
    return maps, lens


def fmt_us(ns):
    return f"{ns / 1000.0:10.2f}"


def main():
    pf, nat, wasm = (load(p) for p in sys.argv[1:4])
    names = list(nat[0].keys())
    hdr = (f"{'map':<12} {'queries':>7} {'PF.js us':>10} {'native us':>10} {'wasm us':>10} "
           f"{'PF/native':>10} {'PF/wasm':>9} {'wasm/nat':>9} {'ns/exp nat':>10} {'mismatch':>8}")
    print(hdr)
    print("-" * len(hdr))
    tot = {"pf": 0.0, "nat": 0.0, "wasm": 0.0, "q": 0}
    all_mismatch = []
    for m in names:
        p, n, w = pf[0][m], nat[0][m], wasm[0][m]
        mism = []
        for i in range(n["queries"]):
            a, b, c = pf[1].get((m, i)), nat[1].get((m, i)), wasm[1].get((m, i))
            if a is None or b is None or c is None or abs(a - b) > 1e-4 or abs(b - c) > 1e-4:
                mism.append((m, i, a, b, c))
        all_mismatch += mism
        nsexp = n["mean_ns"] * n["queries"] / n["expansions"] if n["expansions"] > 0 else float("nan")
        print(f"{m:<12} {n['queries']:>7} {fmt_us(p['mean_ns'])} {fmt_us(n['mean_ns'])} {fmt_us(w['mean_ns'])} "
              f"{p['mean_ns'] / n['mean_ns']:>10.1f} {p['mean_ns'] / w['mean_ns']:>9.1f} "
              f"{w['mean_ns'] / n['mean_ns']:>9.2f} {nsexp:>10.1f} {len(mism):>8}")
        tot["pf"] += p["mean_ns"] * n["queries"]
        tot["nat"] += n["mean_ns"] * n["queries"]
        tot["wasm"] += w["mean_ns"] * n["queries"]
        tot["q"] += n["queries"]
    q = tot["q"]
    print("-" * len(hdr))
    print(f"{'all':<12} {q:>7} {fmt_us(tot['pf'] / q)} {fmt_us(tot['nat'] / q)} {fmt_us(tot['wasm'] / q)} "
          f"{tot['pf'] / tot['nat']:>10.1f} {tot['pf'] / tot['wasm']:>9.1f} {tot['wasm'] / tot['nat']:>9.2f}")
    print()
    print("per-query mean of the search only (us); ratios > 1 mean the second is faster; 'all' weights by queries")
    if all_mismatch:
        print(f"path-length mismatches: {len(all_mismatch)} (map, query, PF.js, native, wasm):")
        for x in all_mismatch[:20]:
            print("  ", x)
        return 1
    print(f"path lengths: all {q} queries agree (PathFinding.js, native, wasm; |diff| <= 1e-4)")
    return 0


if __name__ == "__main__":
    sys.exit(main())
