#!/usr/bin/env python3
"""Cold start of every planner, as a user sees it: a fresh `fieldstar batch` process plans one
query six times (the same start and goal), and the first query's time is compared with the
median of the other five. Each planner and map is run in --runs fresh processes (default 5),
interleaved; the ratio is the smallest first time over the smallest repeat time (the machine is
shared: minima).

usage: bench/cold_start.py FIELDSTAR [--runs N] [--algo A ...] [--map M.map ...] [--against FIELDSTAR2]

Without --map: every bundled Moving AI map that has a .scen (its middle query), and the others
with a query between the two free cells farthest apart along the first free row and column.
--against runs a second build the same way, interleaved, and prints both (before / after).
Prints one row per map and planner: first ms, repeat ms, ratio; the summary line gives the worst
ratio per planner. The times are each query's own time_ms (the planner's clock), as batch
reports them; the set-up of the planner (made before the queries) is not in them.
"""
import json
import os
import statistics
import subprocess
import sys
import tempfile

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
ALGOS = ["astar", "jps", "theta", "hybrid", "modified-apf", "apf"]
REPEATS = 6


def maps_with_queries():
    folder = os.path.join(ROOT, "assets", "maps")
    out = []
    for name in sorted(os.listdir(folder)):
        if not name.endswith(".map"):
            continue
        path = os.path.join(folder, name)
        scen = path + ".scen"
        if os.path.exists(scen):
            lines = [l for l in open(scen).read().splitlines()[1:] if l.strip()]
            f = lines[len(lines) // 2].split("\t")
            query = (int(f[4]), int(f[5]), int(f[6]), int(f[7]))
        else:
            query = far_pair(path)
        out.append((path, query))
    return out


def far_pair(path):
    rows = open(path).read().splitlines()
    h = int(rows[1].split()[1])
    grid = rows[4:4 + h]
    free = [(x, y) for y, r in enumerate(grid) for x, c in enumerate(r) if c in ".GS"]
    a, b = free[0], free[-1]
    return (a[0], a[1], b[0], b[1])


def scen_for(path, query):
    rows = open(path).read().splitlines()
    h, w = int(rows[1].split()[1]), int(rows[2].split()[1])
    line = "0\t%s\t%d\t%d\t%d\t%d\t%d\t%d\t0\n" % (os.path.basename(path), w, h, *query)
    tmp = tempfile.NamedTemporaryFile("w", suffix=".scen", delete=False)
    tmp.write("version 1\n" + line * REPEATS)
    tmp.close()
    return tmp.name


def run(binary, algo, path, scen):
    out = subprocess.run([binary, "batch", "--map", path, "--scen", scen, "--algo", algo, "--jobs", "1",
                          "--format", "json"], capture_output=True, text=True)
    if out.returncode not in (0, 1):
        raise SystemExit("%s batch failed on %s: %s" % (binary, path, out.stderr.strip()))
    times = [json.loads(l)["time_ms"] for l in out.stdout.splitlines() if '"summary"' not in l]
    return times[0], statistics.median(times[1:])


def main():
    args = sys.argv[1:]
    if not args or args[0].startswith("-"):
        print(__doc__, file=sys.stderr)
        return 2
    binaries = [args.pop(0)]
    runs, algos, maps = 5, [], []
    while args:
        flag = args.pop(0)
        if flag == "--runs":
            runs = int(args.pop(0))
        elif flag == "--algo":
            algos.append(args.pop(0))
        elif flag == "--map":
            p = args.pop(0)
            maps.append((p, far_pair(p)))
        elif flag == "--against":
            binaries.insert(0, args.pop(0))
        else:
            raise SystemExit("unknown option " + flag)
    algos = algos or ALGOS
    maps = maps or maps_with_queries()
    labels = ["before", "after"] if len(binaries) == 2 else ["fieldstar"]
    worst = {(b, a): 0.0 for b in labels for a in algos}
    print("%-26s %-13s" % ("map", "planner") + "".join(" %10s %10s %7s" % (l + " 1st", "repeat", "ratio") for l in labels))
    for path, query in maps:
        scen = scen_for(path, query)
        try:
            for algo in algos:
                best = {l: None for l in labels}
                for _ in range(runs):
                    for label, binary in zip(labels, binaries):  # interleaved
                        first, repeat = run(binary, algo, path, scen)
                        if best[label] is not None:
                            first, repeat = min(first, best[label][0]), min(repeat, best[label][1])
                        best[label] = (first, repeat)
                cells = ""
                for label in labels:
                    first, repeat = best[label]
                    ratio = first / repeat if repeat > 0 else float("inf")
                    worst[(label, algo)] = max(worst[(label, algo)], ratio)
                    cells += " %10.4f %10.4f %7.2f" % (first, repeat, ratio)
                print("%-26s %-13s%s" % (os.path.basename(path)[:26], algo, cells), flush=True)
        finally:
            os.unlink(scen)
    for label in labels:
        print("worst first/repeat (%s): " % label + ", ".join("%s %.2f" % (a, worst[(label, a)]) for a in algos))
    return 0


if __name__ == "__main__":
    sys.exit(main())
