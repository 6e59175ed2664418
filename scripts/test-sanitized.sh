#!/usr/bin/env bash
# Configure build-asan/ with AddressSanitizer + UndefinedBehaviorSanitizer
# (BAGNOLD_SANITIZE=address,undefined, gcc; no bench/ programs: speed is not
# measured sanitized), build it and run the default suite
# under them (tests/CMakeLists.txt sets ASAN/UBSAN/LSAN_OPTIONS for every test).
#   scripts/test-sanitized.sh                 every test not labelled slow
#   scripts/test-sanitized.sh -L 'unit|ed|fuzz'   extra arguments go to ctest
#   BAGNOLD_TEST_ALL=1 scripts/test-sanitized.sh  include slow tests
# Environment: BAGNOLD_ASAN_BUILD_DIR (default <repo>/build-asan),
# BAGNOLD_JOBS (default 2), BAGNOLD_LAMMPS_SOURCE_DIR (default .cache/lammps-src/src).
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build_dir="${BAGNOLD_ASAN_BUILD_DIR:-$here/build-asan}"
jobs="${BAGNOLD_JOBS:-2}"
lammps_src="${BAGNOLD_LAMMPS_SOURCE_DIR:-$here/.cache/lammps-src/src}"
launcher=()
if command -v ccache >/dev/null; then
  export CCACHE_BASEDIR="${CCACHE_BASEDIR:-$here}"
  launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache -DCMAKE_C_COMPILER_LAUNCHER=ccache)
fi
cmake -S "$here" -B "$build_dir" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DCMAKE_C_COMPILER=gcc -DCMAKE_CXX_COMPILER=g++ "${launcher[@]}" \
  -DBAGNOLD_SANITIZE=address,undefined -DBAGNOLD_BUILD_BENCH=OFF -DBAGNOLD_LAMMPS_SOURCE_DIR="$lammps_src"
cmake --build "$build_dir" -j "$jobs"
cd "$build_dir"
exclude=(-LE slow)
[[ "${BAGNOLD_TEST_ALL:-0}" == 1 ]] && exclude=()
ctest --output-on-failure --parallel "$jobs" "${exclude[@]}" "$@"
