#!/usr/bin/env python3
"""bench/wasm/table.py: the table of bench/wasm/run from fieldstar_core_bench outputs.

    table.py native=FILE[,FILE...] LABEL=FILE[,FILE...] ...

The first argument is the reference (native). Per workload, the smallest min_ns over a label's files
(the rounds); per wasm label the ratio to native, and per kind (astar, jps, hybrid, field) the
geometric mean of the ratios over its workloads. Exit 1 when a check value differs from native's.
"""
import math
import sys


def read_runs(files):
    best, checks = {}, {}
    for path in files:
        with open(path) as f:
            for line in f:
                parts = line.split()
                if len(parts) != 7 or parts[1] != "min_ns":
                    continue
                name, ns, check = parts[0], float(parts[2]), parts[6]
                best[name] = min(ns, best.get(name, math.inf))
                checks[name] = check
    return best, checks


def main(argv):
    runs = []
    for arg in argv:
        label, _, files = arg.partition("=")
        if not files:
            sys.exit(f"table.py: '{arg}' is not LABEL=FILE[,FILE...]")
        runs.append((label, *read_runs(files.split(","))))
    (ref_label, ref, ref_checks), others = runs[0], runs[1:]
    header = f"{'workload':18} {ref_label + ' us':>14}" + "".join(f" {l + ' us':>16} {'x':>6}" for l, _, _ in others)
    print(header)
    print("-" * len(header))
    mismatches, ratios = 0, {l: {} for l, _, _ in others}
    for name, ns in ref.items():
        row = f"{name:18} {ns / 1e3:14.1f}"
        for label, best, checks in others:
            if name not in best:
                row += f" {'-':>16} {'-':>6}"
                continue
            ratio = best[name] / ns
            ratios[label].setdefault(name.split("-")[0], []).append(ratio)
            mismatch = checks[name] != ref_checks[name]
            mismatches += mismatch
            row += f" {best[name] / 1e3:16.1f} {ratio:6.2f}" + (" CHECK MISMATCH" if mismatch else "")
        print(row)
    print()
    for label, kinds in ratios.items():
        means = ", ".join(f"{k} {math.exp(sum(map(math.log, r)) / len(r)):.2f}x" for k, r in kinds.items())
        print(f"{label} / {ref_label} (geometric mean per kind): {means}")
    if mismatches:
        print(f"{mismatches} check value(s) differ from {ref_label}: the builds do not compute the same", file=sys.stderr)
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
