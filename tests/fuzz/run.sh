#!/usr/bin/env bash
# Runs libFuzzer targets for a bounded time, in parallel, and fails if any finds a crash, a leak,
# a sanitizer report, a time-out (60 s for one input: the sanitizers make code ~10x slower, and a
# target that errors after 1 s in the Release build takes 10 s here) or more than 2 GB of memory.
#   tests/fuzz/run.sh BUILD_DIR SECONDS [NAME...]     (default: all targets)
# New inputs go to BUILD_DIR/fuzz/corpus/NAME (the seeds in tests/fuzz/corpus/NAME and the inputs
# that once crashed, tests/fuzz/regressions/NAME, are only read);
# a crashing input is saved as BUILD_DIR/fuzz/artifacts/NAME-crash-... and named in the log.
# Replay one with: BUILD_DIR/fuzz/fuzz_NAME FILE
set -euo pipefail
here="$(cd "$(dirname "$0")" && pwd)"
build="$(cd "$1" && pwd)"
seconds="$2"
shift 2
names=("$@")
[ ${#names[@]} -gt 0 ] || names=(expression scenario style manifest cli)

# Longest input per target: enough for every construct, short enough that a time budget of a
# minute explores rather than builds megabyte inputs.
max_len() {
  case "$1" in
    expression) echo 256 ;;
    cli) echo 512 ;;
    *) echo 4096 ;;
  esac
}

dictionary() {
  case "$1" in
    expression | cli) echo "$1" ;;
    *) echo yaml ;;
  esac
}

export ASAN_OPTIONS="detect_leaks=1:abort_on_error=1:strict_string_checks=1"
export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1"
mkdir -p "$build/fuzz/artifacts" "$build/fuzz/tmp"
export TMPDIR="$build/fuzz/tmp"  # the targets' scratch folders: a killed or timed-out run leaves them here
pids=()
for name in "${names[@]}"; do
  work="$build/fuzz/corpus/$name"
  mkdir -p "$work"
  flags=(-max_total_time="$seconds" -max_len="$(max_len "$name")" -timeout=60 -rss_limit_mb=2048
         -print_final_stats=1 -artifact_prefix="$build/fuzz/artifacts/$name-")
  flags+=(-dict="$here/$(dictionary "$name").dict")
  inputs=("$work" "$here/corpus/$name")
  [ -d "$here/regressions/$name" ] && inputs+=("$here/regressions/$name")  # crashes found before: run first
  "$build/fuzz/fuzz_$name" "${flags[@]}" "${inputs[@]}" > "$build/fuzz/$name.log" 2>&1 &
  pids+=($!)
done
failed=0
for i in "${!names[@]}"; do
  name="${names[$i]}"
  if wait "${pids[$i]}"; then
    echo "fuzz $name: clean ($(grep -m1 -o 'stat::number_of_executed_units: [0-9]*' "$build/fuzz/$name.log" | grep -o '[0-9]*$') inputs in ${seconds} s)"
  else
    failed=1
    echo "fuzz $name: FAILED; the end of $build/fuzz/$name.log:" >&2
    tail -n 40 "$build/fuzz/$name.log" >&2
  fi
done
exit "$failed"
