#!/usr/bin/env bash
# Whole-process CPU time (user + system) of the 10 s 1280x720 MP4 of Figure 1(b) drawn by two
# builds of tptdg-figure, and of ffmpeg encoding 300 testsrc2 frames of that size with the same
# x264 settings (what bench_animate compares against), alternating in one run so that the load
# of a shared machine falls on all three alike. Prints every run, then the medians and ratios.
# Usage: bench/animate_before_after.sh BEFORE_CLI AFTER_CLI [ROUNDS (default 5)]
set -euo pipefail
before=$1 after=$2 rounds=${3:-5}
source_dir=$(cd "$(dirname "$0")/.." && pwd)
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
cpu() { /usr/bin/time -f '%U %S' -o "$out/time" "$@" > /dev/null 2>&1; awk '{ print $1 + $2 }' "$out/time"; }
animate() {
  cpu "$1" animate "$source_dir/examples/paper-capture.yaml" --pursuer-strategy pure-pursuit --duration 10 \
    --fps 30 --hold 0 --quiet -o "$out/a.mp4"
}
echo "load average at start: $(cut -d' ' -f1-3 /proc/loadavg)"
for ((i = 1; i <= rounds; ++i)); do
  b=$(animate "$before")
  a=$(animate "$after")
  f=$(cpu ffmpeg -v error -y -f lavfi -i testsrc2=size=1280x720:rate=30 -frames:v 300 -c:v libx264 \
        -preset veryfast -pix_fmt yuv420p "$out/f.mp4")
  echo "round $i: before $b s, after $a s, ffmpeg $f s (CPU)"
  echo "$b $a $f" >> "$out/runs"
done
echo "load average at end: $(cut -d' ' -f1-3 /proc/loadavg)"
for k in 1 2 3; do sort -n -k$k "$out/runs" | awk -v k=$k '{ v[NR] = $k } END { print v[int((NR + 1) / 2)] }'; done |
  paste -sd' ' | awk '{ printf "medians: before %.2f s, after %.2f s, ffmpeg %.2f s; before/ffmpeg %.2f x, after/ffmpeg %.2f x, after/before %.2f x\n", $1, $2, $3, $1 / $3, $2 / $3, $2 / $1 }'
