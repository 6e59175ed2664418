#!/usr/bin/env bash
# The build's own options refuse a bad value before anything is built, naming
# the value and what is valid, with a non-zero exit:
#   -DBAGNOLD_SANITIZE=thread          not offered (ThreadSanitizer cannot run
#                                      beside the uninstrumented OpenMPI);
#   -DBAGNOLD_SANITIZE=address,bogus   one bad name in a list;
#   -DBAGNOLD_FUZZ=ON with gcc         libFuzzer needs clang;
#   -DBAGNOLD_PLUGIN_LAMMPS=<not a LAMMPS tree>   the path and what a tree has;
#   -DBAGNOLD_PLUGIN_LAMMPS=<a LAMMPS build without PLUGIN>   the setting and its value;
#   scripts/build-lammps.sh --bogus    exit 2, its valid arguments named;
#   scripts/build-lammps.sh --lammps 20230802   exit 2, the known versions named.
# Usage: build_option_refusals_test.sh SOURCE_DIR CXX_COMPILER
set -euo pipefail
src="$1"
cxx="$2"
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
fail() { echo "FAIL: $1"; [[ -f "${2:-}" ]] && cat "$2"; exit 1; }

# configure_refused NAME PATTERN ARGS...: cmake configure exits non-zero and
# prints PATTERN (a fixed string).
configure_refused() {
  local name="$1" pattern="$2" rc=0
  shift 2
  cmake -S "$src" -B "$work/$name" -DCMAKE_CXX_COMPILER="$cxx" -DBAGNOLD_BUILD_TESTS=OFF -DBAGNOLD_BUILD_BENCH=OFF \
    -DBAGNOLD_BUILD_LAMMPS=OFF -DBAGNOLD_BUILD_LIGGGHTS=OFF "$@" >"$work/$name.log" 2>&1 || rc=$?
  [[ $rc -ne 0 ]] || fail "cmake $* was accepted" "$work/$name.log"
  tr -s ' \n' ' ' <"$work/$name.log" | grep -qF -- "$pattern" || fail "cmake $*: the message lacks '$pattern'" "$work/$name.log"
  [[ ! -f "$work/$name/build.ninja" && ! -f "$work/$name/Makefile" ]] || fail "cmake $* wrote a build system"
  echo "ok: cmake $* refused"
}

configure_refused thread "BAGNOLD_SANITIZE='thread': 'thread' is not a sanitizer of this build (valid: address, undefined, leak;" \
  -DBAGNOLD_SANITIZE=thread
configure_refused list "BAGNOLD_SANITIZE='address,bogus': 'bogus' is not a sanitizer of this build" \
  -DBAGNOLD_SANITIZE=address,bogus
if [[ "$("$cxx" --version | head -1)" != *clang* ]]; then
  configure_refused fuzz-gcc "BAGNOLD_FUZZ=ON needs clang (libFuzzer)" -DBAGNOLD_FUZZ=ON
fi
mkdir -p "$work/not-lammps"
configure_refused plugin-tree \
  "BAGNOLD_PLUGIN_LAMMPS: $work/not-lammps is neither a LAMMPS CMake build tree (CMakeCache.txt) nor a LAMMPS source tree (src/version.h)" \
  -DBAGNOLD_BUILD_LAMMPS=ON -DBAGNOLD_PLUGIN_LAMMPS="$work/not-lammps"
mkdir -p "$work/lammps-without-plugin"
printf '%s\n' "lammps_SOURCE_DIR:STATIC=$work/lammps/cmake" BUILD_SHARED_LIBS:BOOL=ON BUILD_MPI:BOOL=ON \
  PKG_GRANULAR:BOOL=ON PKG_PLUGIN:BOOL=OFF > "$work/lammps-without-plugin/CMakeCache.txt"
configure_refused plugin-off \
  "BAGNOLD_PLUGIN_LAMMPS: the LAMMPS build $work/lammps-without-plugin has PKG_PLUGIN='OFF'; the plugin needs PKG_PLUGIN=on" \
  -DBAGNOLD_BUILD_LAMMPS=ON -DBAGNOLD_PLUGIN_LAMMPS="$work/lammps-without-plugin"

rc=0
bash "$src/scripts/build-lammps.sh" --bogus >"$work/lammps.out" 2>"$work/lammps.err" || rc=$?
[[ $rc -eq 2 ]] || fail "build-lammps.sh --bogus: exit $rc (expected 2)" "$work/lammps.err"
grep -qF "build-lammps.sh: unknown argument '--bogus' (valid: --lammps 20220106|20250204, --print, --list, --help)" "$work/lammps.err" \
  || fail "build-lammps.sh --bogus: the message does not name it" "$work/lammps.err"
[[ ! -s "$work/lammps.out" ]] || fail "build-lammps.sh --bogus printed to stdout" "$work/lammps.out"
echo "ok: build-lammps.sh --bogus refused"
rc=0
bash "$src/scripts/build-lammps.sh" --lammps 20230802 --print >"$work/lammps.out" 2>"$work/lammps.err" || rc=$?
[[ $rc -eq 2 ]] || fail "build-lammps.sh --lammps 20230802: exit $rc (expected 2)" "$work/lammps.err"
grep -qF "build-lammps.sh: --lammps '20230802' is not a known version (valid: --lammps 20220106|20250204," "$work/lammps.err" \
  || fail "build-lammps.sh --lammps 20230802: the message does not name it" "$work/lammps.err"
[[ ! -s "$work/lammps.out" ]] || fail "build-lammps.sh --lammps 20230802 printed to stdout" "$work/lammps.out"
echo "ok: build-lammps.sh --lammps 20230802 refused"
