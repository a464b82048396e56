#!/usr/bin/env bash
# Builds and runs every benchmark, after a note on the machine (CPU, cores, load), so the numbers in
# BENCHMARKS.md can be reproduced: bash bench/run_all.sh [BUILD_DIR]
set -euo pipefail
build=${1:-build}
cmake --build "$build" -j2 --target benchmarks > /dev/null
echo "machine: $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | xargs), $(nproc) cores, $(free -g | awk '/Mem:/{print $2}') GiB"
echo "load average before: $(cut -d' ' -f1-3 /proc/loadavg)"
for b in "$build"/bench/bench_*; do
  [ -x "$b" ] || continue
  echo "== $(basename "$b")"
  "$b" --benchmark_min_time=0.5 2>/dev/null | grep -vE '^(Run on|CPU Caches|  L[123]|Load Average|\*\*\*WARNING)' || true
done
echo "load average after: $(cut -d' ' -f1-3 /proc/loadavg)"
