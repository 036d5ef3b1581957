#!/usr/bin/env python3
"""Benchmark of the Python module (docs/python.md has the figures).

1. Threads: one plan alone, two such plans one after the other, two at once on two threads and
   two at once in two processes (the peer with no GIL at all), interleaved, the minimum of
   --repeat runs each. Two threads / one plan is 1.0 when the plans run fully in parallel on two
   free cores and 2.0 when they run one after the other; two threads / two processes is 1.0 when
   threads are as parallel as processes, whatever the machine's load.
2. Overhead per call: the wall time of fieldstar.plan() (numpy grid in, Result out) and of
   plan_scenario() against the planner's own time_ms + field_ms in the same result, and the
   wall time of one `fieldstar plan` process on the same scenario (spawn, read, plan, print).

    PYTHONPATH=build/test/python /usr/bin/python3 python/bench/threads.py --cli build/test/native/cli/fieldstar
"""

import argparse
import json
import multiprocessing
import subprocess
import threading
import time

import numpy as np

import fieldstar


def open_box(n):
    """An n x n open map whose far corner is walled off: A* expands every reachable cell."""
    g = np.zeros((n, n), dtype=bool)
    g[n - 3:, n - 3] = True
    g[n - 3, n - 3:] = True
    return g, (0, 0), (n - 1, n - 1)


def one(problem, algo):
    t = time.perf_counter()
    fieldstar.plan(*problem, algo=algo)
    return time.perf_counter() - t


def two(problem, algo):
    barrier = threading.Barrier(3)

    def work():
        barrier.wait()
        fieldstar.plan(*problem, algo=algo)

    threads = [threading.Thread(target=work) for _ in range(2)]
    for t in threads:
        t.start()
    barrier.wait()
    t0 = time.perf_counter()
    for t in threads:
        t.join()
    return time.perf_counter() - t0


def two_processes(problem, algo):
    """Two forked processes plan at once; timed from the go signal to both plans' end."""
    ctx = multiprocessing.get_context("fork")
    ready, go, done = ctx.Barrier(3), ctx.Event(), ctx.Queue()

    def work():
        ready.wait()
        go.wait()
        fieldstar.plan(*problem, algo=algo)
        done.put(time.perf_counter())

    procs = [ctx.Process(target=work) for _ in range(2)]
    for p in procs:
        p.start()
    ready.wait()
    t0 = time.perf_counter()
    go.set()
    end = max(done.get(), done.get())
    for p in procs:
        p.join()
    return end - t0


def threads_bench(args):
    for algo in ("astar", "hybrid"):
        problem = open_box(args.size)
        runs = {"one": [], "serial": [], "threads": [], "processes": []}
        one(problem, algo), two(problem, algo)  # warm-up: the allocator's pools, the module's imports
        for _ in range(args.repeat):  # interleaved: the machine's noise hits all alike
            runs["processes"].append(two_processes(problem, algo))
            one(problem, algo)  # untimed: after a fork the first writes to the heap fault (copy on write)
            runs["one"].append(one(problem, algo))
            runs["serial"].append(one(problem, algo) + one(problem, algo))
            runs["threads"].append(two(problem, algo))
        best = {k: min(v) for k, v in runs.items()}
        print("threads  %-6s %dx%d, min of %d: one plan %.1f ms, two in a row %.1f ms, two threads %.1f ms, "
              "two processes %.1f ms; threads / one %.2f, threads / processes %.2f"
              % (algo, args.size, args.size, args.repeat, 1e3 * best["one"], 1e3 * best["serial"],
                 1e3 * best["threads"], 1e3 * best["processes"], best["threads"] / best["one"],
                 best["threads"] / best["processes"]))


def overhead_bench(args):
    grid = np.zeros((64, 64), dtype=bool)
    grid[8:56, 32] = True
    calls = [("plan 64x64 astar", lambda: fieldstar.plan(grid, (4, 32), (60, 32), algo="astar")),
             ("plan 64x64 hybrid", lambda: fieldstar.plan(grid, (4, 32), (60, 32))),
             ("plan_scenario arena", lambda: fieldstar.plan_scenario("arena")),
             ("plan_scenario case2", lambda: fieldstar.plan_scenario("case2"))]
    for name, call in calls:
        best, inner = float("inf"), 0.0
        for _ in range(args.calls):
            t = time.perf_counter()
            r = call()
            wall = time.perf_counter() - t
            if wall < best:
                best, inner = wall, (r.time_ms + r.field_ms) / 1e3
        print("overhead %-20s wall %.3f ms, time_ms + field_ms %.3f ms, outside the planner %.3f ms (min of %d)"
              % (name, 1e3 * best, 1e3 * inner, 1e3 * (best - inner), args.calls))
    if args.cli:
        for scenario in ("arena", "case2"):
            best, inner = float("inf"), 0.0
            for _ in range(args.repeat):
                t = time.perf_counter()
                out = subprocess.run([args.cli, "plan", "--scenario", scenario], capture_output=True, check=False).stdout
                wall = time.perf_counter() - t
                if wall < best:
                    j = json.loads(out)
                    best, inner = wall, (j["time_ms"] + j["field_ms"]) / 1e3
            print("overhead cli %-16s process %.3f ms, time_ms + field_ms %.3f ms (min of %d)"
                  % (scenario, 1e3 * best, 1e3 * inner, args.repeat))


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--size", type=int, default=700, help="side of the open map of the thread runs [cells]")
    ap.add_argument("--repeat", type=int, default=9, help="runs of each thread case and CLI process")
    ap.add_argument("--calls", type=int, default=200, help="calls of each overhead case")
    ap.add_argument("--cli", help="the fieldstar binary, for its process time")
    args = ap.parse_args()
    threads_bench(args)
    overhead_bench(args)


if __name__ == "__main__":
    main()
