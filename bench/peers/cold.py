#!/usr/bin/env python3
"""Cold runs against warthog, timed as a user times them: every query in the sum, a fresh process
per run (the process's first query included).

usage: cold.py FIELDSTAR [--warthog-astar BIN] [--warthog-jps BIN] [--runs R] [--queries N]
               [--longest-first] MAP SCEN [MAP SCEN ...]

For every map, N queries (default 25) are taken evenly spaced over the .scen (query k of n at
index floor(k * n / N)); a .scen runs from short to long queries, so the first is a short one,
and --longest-first runs them in reverse order (the process's first query is the longest). Each runner plans all of them in one fresh process, R times (default 5),
the runners interleaved: fieldstar `batch --algo astar|jps --jobs 1 --format json` (each query's
time_ms, the planner's own clock) and warthog's `warthog --alg astar` / `warthog-jps --alg jps`
(each query's nanos column: its search timer, which starts after the map, the expansion policy
and the node pool's block table and first 1 MB chunk are made; the nodes themselves are made in
blocks of 8 on first touch, inside the timer). Warthog reads S, W, T, O and @ as walls and
fieldstar reads '.', 'G' and 'S' as passable, so warthog gets a copy of each map in which exactly
those three are '.' and every other cell '@'.

Prints per map and runner: the sum over all N queries, the sum without the first, the first
query, the median of the rest, and first / median; each is the smallest over the R runs (the
machine is shared: minima), then ours / warthog's for A* and JPS. Exit 1 when a path length
differs between the runners (|diff| <= 1e-4 or 1e-5 relative: warthog prints 6 digits), 2 on
bad usage or a failed run.
"""
import json
import os
import statistics
import subprocess
import sys
import tempfile

PASSABLE = ".GS"  # fieldstar's passable cells (Moving AI: S is swamp, passable)


def fail(message):
    """Bad usage or a failed run: the message on stderr, exit 2 (1 is a path-length mismatch)."""
    print(message, file=sys.stderr)
    sys.exit(2)


def pick(scen, n):
    """The scenario's header and n query lines spread evenly over it."""
    with open(scen) as fh:
        lines = [l if l.endswith("\n") else l + "\n" for l in fh if len(l.split("\t")) >= 9]
    if n <= 0 or n >= len(lines):
        return lines
    return [lines[k * len(lines) // n] for k in range(n)]


def warthog_map(path, folder):
    """A copy of the map whose cells are '.' where fieldstar passes and '@' elsewhere."""
    with open(path) as fh:
        rows = fh.read().splitlines()
    body = rows.index("map") + 1
    grid = ["".join("." if c in PASSABLE else "@" for c in r) for r in rows[body:] if r]
    out = os.path.join(folder, os.path.basename(path))
    with open(out, "w") as fh:
        fh.write("\n".join(rows[:body] + grid) + "\n")
    return out


def run_fieldstar(binary, algo, map_path, scen):
    out = subprocess.run([binary, "batch", "--map", map_path, "--scen", scen, "--algo", algo, "--jobs", "1",
                          "--format", "json"], capture_output=True, text=True)
    if out.returncode not in (0, 1):
        fail(f"{binary} batch --algo {algo} failed on {map_path}: {out.stderr.strip()}")
    rows = [json.loads(l) for l in out.stdout.splitlines() if l.strip() and '"summary"' not in l]
    return [r["time_ms"] for r in rows], [r["length"] for r in rows]


def run_warthog(binary, alg, map_path, scen):
    out = subprocess.run([binary, "--alg", alg, "--scen", scen, "--map", map_path], capture_output=True, text=True)
    if out.returncode != 0:
        fail(f"{binary} --alg {alg} failed on {map_path}: {out.stderr.strip()}")
    times, lens = [], []
    for line in out.stdout.splitlines()[1:]:  # id alg expanded generated reopen surplus heapops nanos plen pcost
        f = line.split("\t")
        if len(f) >= 10:
            times.append(int(f[7]) / 1e6)
            lens.append(float(f[9]))
    return times, lens


def stats(times):
    rest = times[1:]
    med = statistics.median(rest) if rest else float("nan")
    return {"all": sum(times), "rest": sum(rest), "first": times[0], "median": med}


def best_of(runs):
    """Each statistic's smallest value over the runs; first / median from those minima."""
    best = {k: min(s[k] for s in runs) for k in runs[0]}
    best["ratio"] = best["first"] / best["median"] if best["median"] > 0 else float("inf")
    return best


def parse(args):
    if not args or args[0].startswith("-"):
        fail(__doc__)
    opts = {"fieldstar": args.pop(0), "wh-astar": None, "wh-jps": None, "runs": 5, "queries": 25,
            "longest-first": False}
    pairs = []
    while args:
        a = args.pop(0)
        if a in ("--warthog-astar", "--warthog-jps") and args:
            opts["wh-" + a.rsplit("-", 1)[1]] = args.pop(0)
        elif a == "--longest-first":
            opts["longest-first"] = True
        elif a in ("--runs", "--queries") and args:
            value = args.pop(0)
            if not value.isdigit():
                fail(f"{a} {value!r}: must be a non-negative integer")
            opts[a[2:]] = int(value)
        elif not a.startswith("-") and args:
            pairs.append((a, args.pop(0)))
        else:
            fail(f"bad argument {a!r}\n{__doc__}")
    if opts["runs"] < 1 or not pairs:
        fail(__doc__)
    for path in (p for pair in pairs for p in pair):
        if not os.path.isfile(path):
            fail(f"{path}: no such file")
    return opts, pairs


def runners(opts):
    fs = opts["fieldstar"]
    out = [("astar", lambda m, w, s: run_fieldstar(fs, "astar", m, s)),
           ("jps", lambda m, w, s: run_fieldstar(fs, "jps", m, s))]
    if opts["wh-astar"]:
        out.append(("wh-astar", lambda m, w, s: run_warthog(opts["wh-astar"], "astar", w, s)))
    if opts["wh-jps"]:
        out.append(("wh-jps", lambda m, w, s: run_warthog(opts["wh-jps"], "jps", w, s)))
    return out


def measure(opts, map_path, scen_path, folder):
    """{runner: best stats} and the number of path-length mismatches on one map."""
    lines = pick(scen_path, opts["queries"])
    if opts["longest-first"]:
        lines.reverse()
    scen = os.path.join(folder, "cold.scen")
    with open(scen, "w") as fh:
        fh.write("version 1\n" + "".join(lines))
    wmap = warthog_map(map_path, folder)
    runs, lens = {}, {}
    for _ in range(opts["runs"]):
        for label, fn in runners(opts):  # interleaved
            times, lengths = fn(map_path, wmap, scen)
            if len(times) != len(lines):
                fail(f"{label}: {len(times)} results for {len(lines)} queries on {map_path}")
            runs.setdefault(label, []).append(stats(times))
            lens[label] = lengths
    bad = 0
    for label, ls in lens.items():
        for k, (a, b) in enumerate(zip(ls, lens["astar"])):
            tol = max(1e-4, 1e-5 * abs(b)) if label.startswith("wh-") else 1e-4
            if abs(a - b) > tol:
                print(f"path length differs: {label} query {k} on {os.path.basename(map_path)}: {a} vs astar {b}")
                bad += 1
    return {label: best_of(r) for label, r in runs.items()}, bad


def print_map(name, best):
    for label, b in best.items():
        print(f"| {name} | {label} | {b['all']:.3f} | {b['rest']:.3f} | {b['first']:.4f} | {b['median']:.4f} "
              f"| {b['ratio']:.2f} |")


def print_ratios(totals):
    """Ours / warthog's over all maps, with and without each map's first query."""
    compared = [(o, t) for o, t in (("astar", "wh-astar"), ("jps", "wh-jps")) if t in totals]
    if not compared:
        return
    print()
    print("| search | ours / warthog, all queries | ours / warthog, without the 1st |")
    print("|---|---:|---:|")
    for ours, theirs in compared:
        o, t = totals[ours], totals[theirs]
        print(f"| {ours} | {o['all'] / t['all']:.2f} ({o['all']:.3f} / {t['all']:.3f} ms) "
              f"| {o['rest'] / t['rest']:.2f} ({o['rest']:.3f} / {t['rest']:.3f} ms) |")


def main():
    opts, pairs = parse(sys.argv[1:])
    order = "longest first" if opts["longest-first"] else "in .scen order"
    print(f"cold: {opts['queries']} queries per map ({order}), fresh process per run, min of {opts['runs']} runs, "
          f"load average {open('/proc/loadavg').read().split()[0]}; times in ms")
    print("| map | runner | sum, all | sum without 1st | 1st | median of rest | 1st / median |")
    print("|---|---|---:|---:|---:|---:|---:|")
    totals, bad = {}, 0
    for map_path, scen_path in pairs:
        with tempfile.TemporaryDirectory() as folder:
            best, mismatches = measure(opts, map_path, scen_path, folder)
        bad += mismatches
        print_map(os.path.basename(map_path).rsplit(".", 1)[0], best)
        for label, b in best.items():
            t = totals.setdefault(label, {"all": 0.0, "rest": 0.0})
            t["all"] += b["all"]
            t["rest"] += b["rest"]
        sys.stdout.flush()
    print_ratios(totals)
    print("path lengths: " + (f"{bad} mismatches" if bad else "all agree"))
    return 1 if bad else 0


if __name__ == "__main__":
    sys.exit(main())
