#!/usr/bin/env bash
# bench/scale_run.sh: the scale figures of docs/performance.md and the chart docs/perf-scale.svg.
# 8-connected A* corner to corner on random maps with 25% obstacles (seed 1, corners cleared),
# 256^2 .. 4096^2 and 1500x650, each in its own process (peak RSS from getrusage), once with the
# search alone and once with the World (distance field) built first, as `fieldstar plan` does.
#   bench/scale_run.sh [BUILD_DIR]     (default <repo>/build-bench; needs fieldstar_scale built)
set -euo pipefail
repo="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="${1:-$repo/build-bench}"
bin="$build/bench/fieldstar_scale"
[[ -x "$bin" ]] || cmake --build "$build" --target fieldstar_scale -j2 >/dev/null
out="$build/scale.txt"
: >"$out"
for size in "256 256" "512 512" "1024 1024" "2048 2048" "4096 4096" "1500 650"; do
  for mode in "" "--world"; do
    # shellcheck disable=SC2086
    "$bin" $size --density 0.25 --seed 1 $mode | tee -a "$out"
  done
done
/usr/bin/python3 "$repo/bench/scale_svg.py" "$out" "$repo/docs/perf-scale.svg"
echo "wrote $out and docs/perf-scale.svg"
