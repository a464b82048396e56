#!/usr/bin/env bash
# Installs the build tree into a scratch prefix, then checks the installed package as its users
# meet it: a CMake project that finds it with find_package(tptdg) and sets no C++ standard, the
# same program built with `pkg-config --cflags --libs tptdg`, the installed tool reading its
# installed data although the source tree exists, and no test helper installed.
# With PYTHON and PYTHON_DIR (the package's interpreter and install directory under the prefix),
# the installed Python package is imported from there and draws and solves.
# Arguments: BUILD_DIR SOURCE_DIR SCRATCH_DIR [PYTHON PYTHON_DIR].
set -euo pipefail
build=$1 source=$2 scratch=$3 python=${4:-} python_dir=${5:-}
prefix=$scratch/prefix
rm -rf "$scratch" && mkdir -p "$scratch"

# Runs "$@" with its output in $scratch/NAME.log, shown if it fails.
step() {
  local name=$1
  shift
  if ! "$@" > "$scratch/$name.log" 2>&1; then
    echo "downstream test: $name failed: $*" >&2
    cat "$scratch/$name.log" >&2
    exit 1
  fi
}
fail() {
  echo "downstream test: $*" >&2
  exit 1
}

step install cmake --install "$build" --prefix "$prefix"
for helper in include/tptdg/render/test_pattern.hpp lib/libtptdg_test_pattern.a; do
  [[ ! -e $prefix/$helper ]] || fail "the test helper $helper is installed"
done

# CMake: find_package(tptdg), link tptdg::figures; solve, draw a figure, write a report.
step configure cmake -S "$source/tests/downstream" -B "$scratch/cmake-build" -DCMAKE_PREFIX_PATH="$prefix"
step build cmake --build "$scratch/cmake-build"
mkdir -p "$scratch/cmake-out"
step run-cmake-consumer "$scratch/cmake-build/downstream" "$scratch/cmake-out"
grep -qx "templates: $prefix/share/tptdg/templates" "$scratch/run-cmake-consumer.log" ||
  fail "the installed library does not read its installed templates: $(grep templates: "$scratch/run-cmake-consumer.log")"

# pkg-config (what Make and Meson use): the same program.
export PKG_CONFIG_PATH=$prefix/lib/pkgconfig
step pkg-config pkg-config --cflags --libs tptdg
read -ra flags < "$scratch/pkg-config.log"
step build-pkg-config c++ "$source/tests/downstream/main.cpp" -o "$scratch/pkg-config-consumer" "${flags[@]}"
mkdir -p "$scratch/pkg-config-out"
step run-pkg-config-consumer env LD_LIBRARY_PATH="$prefix/lib" "$scratch/pkg-config-consumer" "$scratch/pkg-config-out"

# The installed tool: a style that exists only in the installed share/ is found.
cp "$prefix/share/tptdg/templates/styles/web.yaml" "$prefix/share/tptdg/templates/styles/installed-only.yaml"
step installed-tool "$prefix/bin/tptdg-figure" render "$source/examples/circle.yaml" --style installed-only \
  -o "$scratch/installed-tool.svg"
if [[ -n $python ]]; then
  # From another directory, so neither build/python nor the source tree can be imported instead.
  (cd "$scratch" && step python-package env PYTHONPATH="$prefix/$python_dir" "$python" -c "
import tptdg
assert tptdg.__file__.startswith('$prefix/'), tptdg.__file__
print(tptdg.solve(tptdg.load_scenario('$source/examples/circle.yaml'))['winner'])
assert tptdg.figure(tptdg.load_scenario('$source/examples/circle.yaml'))._repr_png_().startswith(b'\\x89PNG')
")
  echo "downstream test: the installed Python package in $prefix/$python_dir imports, solves and draws"
fi
echo "downstream test: CMake and pkg-config consumers built and ran; the installed tool reads $prefix/share"
