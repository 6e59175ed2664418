#!/usr/bin/env bash
# Build LAMMPS from Debian's source package of the installed version, with the
# PLUGIN, GRANULAR and MPI packages, so `plugin load bagnold_plugin.so` can be
# tested in a real LAMMPS (Debian's own build has no PLUGIN package).
#
#   scripts/build-lammps.sh            build once, then reuse; prints the lmp path last
#   scripts/build-lammps.sh --print    print the lmp path if built, else exit 1
#
# The build is cached outside the clone, so fresh clones on one machine share it:
#   ${BAGNOLD_LAMMPS_BUILD_CACHE:-${XDG_CACHE_HOME:-$HOME/.cache}/bagnold/lammps-<version>}
# It takes about 10 min on 2 cores the first time (docs/styles/README.md) and
# nothing afterwards. The compiler flags are Debian's (dpkg-buildflags, less -g),
# so LAMMPS' own arithmetic is compiled as in the installed liblammps and a run
# with the plugin matches bagnold-lmp bit for bit.
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
print_only=0
for arg in "$@"; do
  case "$arg" in
    --print) print_only=1 ;;
    -h|--help) sed -n '2,13p' "$0"; exit 0 ;;
    *) echo "build-lammps.sh: unknown argument '$arg' (valid: --print, --help)" >&2; exit 2 ;;
  esac
done

if ! version=$(dpkg-query -W -f='${Version}' liblammps-dev 2>/dev/null) || [[ -z "$version" ]]; then
  echo "build-lammps.sh: liblammps-dev is not installed (run scripts/setup.sh --deps)" >&2
  exit 1
fi
src_version="${version%+b[0-9]*}"
cache="${BAGNOLD_LAMMPS_BUILD_CACHE:-${XDG_CACHE_HOME:-$HOME/.cache}/bagnold/lammps-$src_version}"
lmp="$cache/install/bin/lmp"
# What the cached build was made from; a different recipe rebuilds.
recipe="lammps=$src_version packages=GRANULAR,PLUGIN mpi=on shared=on flags=debian-O2 recipe=1"

if [[ -x "$lmp" && -f "$cache/RECIPE" && "$(cat "$cache/RECIPE")" == "$recipe" ]]; then
  echo "$lmp"
  exit 0
fi
if ((print_only)); then
  echo "build-lammps.sh: no LAMMPS built from source in $cache (run scripts/build-lammps.sh)" >&2
  exit 1
fi

for tool in cmake mpicxx dpkg-source dpkg-buildflags; do
  command -v "$tool" >/dev/null || {
    echo "build-lammps.sh: '$tool' not found (run scripts/setup.sh --deps)" >&2; exit 1; }
done

start=$(date +%s)
mkdir -p "$cache"
srcdir="$cache/lammps-src"
if [[ ! -f "$srcdir/cmake/CMakeLists.txt" ]]; then
  # The deb-src entry comes from fetch_lammps_source.sh (run by setup.sh).
  bash "$here/cmake/fetch_lammps_source.sh" "$here/.cache/lammps-src" >&2
  work="$(mktemp -d "$cache/dl.XXXXXX")"
  trap 'rm -rf "$work"' EXIT
  echo "build-lammps.sh: fetching and unpacking Debian's lammps $src_version source (~80 MB)" >&2
  # apt-get source unpacks with Debian's patches applied, as Debian built it.
  ( cd "$work" && apt-get source -q "lammps=$src_version" >/dev/null 2>"$work/apt.log" ) || {
    cat "$work/apt.log" >&2; echo "build-lammps.sh: apt-get source lammps=$src_version failed" >&2; exit 1; }
  top=$(find "$work" -mindepth 1 -maxdepth 1 -type d -name 'lammps-*' | head -n1)
  [[ -n "$top" && -f "$top/cmake/CMakeLists.txt" ]] || {
    echo "build-lammps.sh: the unpacked source has no cmake/CMakeLists.txt" >&2; exit 1; }
  rm -rf "$srcdir"
  mv "$top" "$srcdir"
fi

cxxflags="$(dpkg-buildflags --get CXXFLAGS | sed -e 's/\(^\| \)-g\( \|$\)/ /' -e 's/-ffile-prefix-map=[^ ]*//') $(dpkg-buildflags --get CPPFLAGS)"
builddir="$cache/build"
rm -f "$cache/RECIPE"
echo "build-lammps.sh: configuring LAMMPS $src_version (GRANULAR, PLUGIN, MPI) in $builddir" >&2
cmake -S "$srcdir/cmake" -B "$builddir" -G Ninja \
  -DCMAKE_BUILD_TYPE=None -DCMAKE_CXX_FLAGS="$cxxflags" \
  -DCMAKE_INSTALL_PREFIX="$cache/install" -DCMAKE_INSTALL_LIBDIR=lib \
  -DCMAKE_INSTALL_RPATH="$cache/install/lib" \
  -DBUILD_SHARED_LIBS=ON -DBUILD_MPI=ON -DBUILD_OMP=ON -DLAMMPS_EXCEPTIONS=OFF \
  -DPKG_GRANULAR=ON -DPKG_PLUGIN=ON -DBUILD_DOC=OFF -DBUILD_TOOLS=OFF >"$cache/configure.log" 2>&1 || {
  tail -n 30 "$cache/configure.log" >&2; echo "build-lammps.sh: cmake configure failed ($cache/configure.log)" >&2; exit 1; }
echo "build-lammps.sh: compiling (about 10 min on 2 cores; log $cache/build.log)" >&2
cmake --build "$builddir" --parallel "$(nproc)" >"$cache/build.log" 2>&1 || {
  tail -n 30 "$cache/build.log" >&2; echo "build-lammps.sh: build failed ($cache/build.log)" >&2; exit 1; }
cmake --install "$builddir" >"$cache/install.log" 2>&1 || {
  tail -n 30 "$cache/install.log" >&2; echo "build-lammps.sh: install failed" >&2; exit 1; }
[[ "$("$lmp" -h)" == *PLUGIN* ]] || { echo "build-lammps.sh: $lmp lacks the PLUGIN package" >&2; exit 1; }
echo "$recipe" > "$cache/RECIPE.tmp" && mv "$cache/RECIPE.tmp" "$cache/RECIPE"
echo "build-lammps.sh: built LAMMPS $src_version in $(( ($(date +%s) - start) / 60 )) min $(( ($(date +%s) - start) % 60 )) s" >&2
echo "$lmp"
