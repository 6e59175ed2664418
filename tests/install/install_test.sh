#!/usr/bin/env bash
# cmake --install of the build, then a project outside the tree finds it with
# find_package(bagnold), links bagnold::analysis and bagnold::ed, and runs.
#   install_test.sh BUILD [CXX [FLAGS]]   FLAGS: compile and link flags of the
#   consumer, those of the build (e.g. its -fsanitize=...)
set -euo pipefail
build="$1"; cxx="${2:-}"; flags="${3:-}"; src="$(cd "$(dirname "$0")" && pwd)/consumer"
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
cmake --install "$build" --prefix "$work/prefix" >"$work/install.log" 2>&1 || { cat "$work/install.log"; exit 1; }
cmake -S "$src" -B "$work/build" -G Ninja -DCMAKE_PREFIX_PATH="$work/prefix" \
  ${cxx:+-DCMAKE_CXX_COMPILER="$cxx"} -DCMAKE_CXX_FLAGS="$flags" -DCMAKE_EXE_LINKER_FLAGS="$flags" >"$work/configure.log" 2>&1 ||
  { cat "$work/configure.log"; exit 1; }
cmake --build "$work/build" >"$work/build.log" 2>&1 || { cat "$work/build.log"; exit 1; }
out="$("$work/build/consumer" "$work/r.h5")"
echo "$out"
grep -q 'mean 2 gc 9.4.* Z 1.25 +- 0.5' <<<"$out"
