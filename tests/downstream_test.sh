#!/usr/bin/env bash
# Installs the build tree into a scratch prefix, then configures, builds and runs a downstream
# project that finds it with find_package(tptdg). Arguments: BUILD_DIR SOURCE_DIR SCRATCH_DIR.
set -euo pipefail
build=$1 source=$2 scratch=$3
rm -rf "$scratch" && mkdir -p "$scratch"
cmake --install "$build" --prefix "$scratch/prefix" > "$scratch/install.log"
cmake -S "$source/tests/downstream" -B "$scratch/build" -DCMAKE_PREFIX_PATH="$scratch/prefix" > "$scratch/configure.log"
cmake --build "$scratch/build" > "$scratch/build.log"
"$scratch/build/downstream"
