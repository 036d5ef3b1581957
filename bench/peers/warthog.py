#!/usr/bin/env python3
"""Runs a warthog build (ShortestPathLab's warthog-core `warthog` or warthog-jps `warthog-jps`
app) on Moving AI queries and prints the peer runners' format (see astar_queries.hpp):

  map <name> queries <n> passes <p> mean_ns <per-query mean> expansions <per pass> status_fail <n>
  len <name> <query index> <path cost>

usage: warthog.py BINARY ALG [--min-seconds S] MAP SCEN [MAP SCEN ...]

The time is warthog's own per-query timer (its "nanos" column: the search, not the path). As the
fieldstar runners, warthog gets a warm-up pass and then whole passes until S seconds (default
0.3) are timed, all in one process: the queries are written to a scenario file repeated that many
times (after a short run that measures one pass), and the first pass's timings are dropped.
Warthog reads S (swamp, passable in the Moving AI format and for fieldstar) as a wall, so it runs
on a copy of each map with fieldstar's passable cells as '.' and all others '@' (cold.py's
warthog_map).
"""
import subprocess
import sys
import tempfile

from cold import warthog_map


def stem(path):
    return path.rsplit("/", 1)[-1].split(".", 1)[0]


def run_once(binary, alg, map_path, scen_path, lines, copies):
    """Runs `copies` passes over the scenario lines in one process; per-query rows of each pass."""
    import os
    import tempfile
    with tempfile.NamedTemporaryFile("w", suffix=".scen", delete=False) as tmp:
        tmp.write("version 1\n")
        for _ in range(copies):
            tmp.writelines(lines)
        name = tmp.name
    try:
        out = subprocess.run([binary, "--alg", alg, "--scen", name, "--map", map_path],
                             check=True, capture_output=True, text=True).stdout
    finally:
        os.unlink(name)
    rows = []
    for line in out.splitlines()[1:]:  # header: id alg expanded generated ... nanos plen pcost
        f = line.split("\t")
        if len(f) < 10:
            continue
        rows.append((int(f[2]), int(f[7]), float(f[9])))
    n = len(lines)
    if len(rows) != n * copies:
        raise SystemExit(f"{binary}: {len(rows)} results for {n * copies} queries on {map_path}")
    return [rows[k * n:(k + 1) * n] for k in range(copies)]


def main():
    args = sys.argv[1:]
    if len(args) < 4:
        print(__doc__, file=sys.stderr)
        return 2
    binary, alg = args[0], args[1]
    rest = args[2:]
    min_seconds = 0.3
    if rest and rest[0] == "--min-seconds":
        min_seconds = float(rest[1])
        rest = rest[2:]
    if len(rest) % 2 != 0:
        print(__doc__, file=sys.stderr)
        return 2
    for i in range(0, len(rest), 2):
        map_path, scen_path = rest[i], rest[i + 1]
        with open(scen_path) as fh:
            lines = [l if l.endswith("\n") else l + "\n" for l in fh if len(l.split("\t")) >= 9]
        with tempfile.TemporaryDirectory() as folder:
            wmap = warthog_map(map_path, folder)
            probe = run_once(binary, alg, wmap, scen_path, lines, 2)  # warm-up + one pass
            rows = probe[0]
            per_pass = max(1, sum(r[1] for r in probe[1]))
            passes = max(1, min(1000, int(min_seconds * 1e9 / per_pass) + 1))
            timed = run_once(binary, alg, wmap, scen_path, lines, passes + 1)[1:]
        total_ns = sum(r[1] for p in timed for r in p)
        n = len(rows)
        name = stem(map_path)
        mean = total_ns / passes / n if n else float("nan")
        print(f"map {name} queries {n} passes {passes} mean_ns {mean:.1f} expansions {sum(r[0] for r in rows)} "
              f"status_fail 0")
        for k, r in enumerate(rows):
            print(f"len {name} {k} {r[2]:.6f}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
