#!/usr/bin/env bash
# Build LAMMPS from a Debian source package with the PLUGIN, GRANULAR and MPI
# packages, so `plugin load bagnold_plugin.so` can be tested in a real LAMMPS
# (Debian's own build has no PLUGIN package). Two versions are known:
#   20220106  bookworm's source of the installed liblammps-dev (LAMMPS 29 Sep 2021)
#   20250204  trixie's source, lammps 20250204+dfsg.1-2 (LAMMPS 4 Feb 2025)
#
#   scripts/build-lammps.sh [--lammps V]          build once, then reuse; prints the lmp path last
#   scripts/build-lammps.sh [--lammps V] --print  print the lmp path if built, else exit 1
#   scripts/build-lammps.sh --list                print "VERSION CACHE" of every known version
# V is 20220106 (the default: the installed version's source) or 20250204.
#
# Each build is cached outside the clone, so fresh clones on one machine share it:
#   ${BAGNOLD_LAMMPS_BUILD_ROOT:-${XDG_CACHE_HOME:-$HOME/.cache}/bagnold}/lammps-<Debian version>
# The first build takes 3-4 min with one job (BAGNOLD_LAMMPS_BUILD_JOBS=1;
# default: all cores) on the 2-core machine (docs/styles/README.md), nothing
# afterwards. Bookworm's gcc and CMake build both. The compiler flags are
# Debian's (dpkg-buildflags, less -g), so LAMMPS' own arithmetic is compiled
# as in the installed liblammps and a run with the plugin in the 20220106
# build matches bagnold-lmp bit for bit.
# Trixie's source index is read through a private apt configuration in the
# cache (its own sources list, lists and package cache); the machine's own apt
# sources and lists are left as they are.
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
print_only=0
list_only=0
want=""
usage_error() {
  echo "build-lammps.sh: $1 (valid: --lammps 20220106|20250204, --print, --list, --help)" >&2
  exit 2
}
while (($#)); do
  case "$1" in
    --print) print_only=1 ;;
    --list) list_only=1 ;;
    --lammps)
      (($# >= 2)) || usage_error "--lammps needs a version"
      want="$2"; shift ;;
    --lammps=*) want="${1#--lammps=}" ;;
    -h|--help) sed -n '2,23p' "$0"; exit 0 ;;
    *) usage_error "unknown argument '$1'" ;;
  esac
  shift
done

root="${BAGNOLD_LAMMPS_BUILD_ROOT:-${XDG_CACHE_HOME:-$HOME/.cache}/bagnold}"
trixie_version="20250204+dfsg.1-2"
installed_source_version() {
  local v
  if ! v=$(dpkg-query -W -f='${Version}' liblammps-dev 2>/dev/null) || [[ -z "$v" ]]; then
    echo "build-lammps.sh: liblammps-dev is not installed (run scripts/setup.sh --deps)" >&2
    return 1
  fi
  # Binary NMUs (+b2) share the source of the version without the suffix.
  echo "${v%+b[0-9]*}"
}

if ((list_only)); then
  if v=$(installed_source_version 2>/dev/null); then echo "${v%%[.+]*} $root/lammps-$v"; fi
  echo "${trixie_version%%+*} $root/lammps-$trixie_version"
  exit 0
fi

case "$want" in
  ""|20220106)
    src_version=$(installed_source_version)
    if [[ -n "$want" && "${src_version%%[.+]*}" != "$want" ]]; then
      echo "build-lammps.sh: --lammps $want is the installed liblammps-dev's source, but that is $src_version" >&2
      exit 1
    fi
    suite=system ;;
  20250204) src_version="$trixie_version"; suite=trixie ;;
  *) usage_error "--lammps '$want' is not a known version" ;;
esac

cache="$root/lammps-$src_version"
lmp="$cache/install/bin/lmp"
# What the cached build was made from; a different recipe rebuilds.
recipe="lammps=$src_version packages=GRANULAR,PLUGIN mpi=on shared=on flags=debian-O2 recipe=1"

if [[ -x "$lmp" && -f "$cache/RECIPE" && "$(cat "$cache/RECIPE")" == "$recipe" ]]; then
  echo "$lmp"
  exit 0
fi
if ((print_only)); then
  echo "build-lammps.sh: no LAMMPS $src_version built from source in $cache (run scripts/build-lammps.sh${want:+ --lammps $want})" >&2
  exit 1
fi

for tool in cmake mpicxx apt-get dpkg-source dpkg-buildflags; do
  command -v "$tool" >/dev/null || {
    echo "build-lammps.sh: '$tool' not found (run scripts/setup.sh --deps)" >&2; exit 1; }
done

start=$(date +%s)
mkdir -p "$cache"
srcdir="$cache/lammps-src"
apt_options=()
if [[ "$suite" == trixie ]]; then
  # A private apt configuration: trixie's source index only, in the cache.
  apt="$root/apt-trixie"
  mkdir -p "$apt/lists/partial" "$apt/cache/archives/partial" "$apt/sources.list.d"
  echo "deb-src [signed-by=/usr/share/keyrings/debian-archive-keyring.gpg] http://deb.debian.org/debian trixie main" \
    > "$apt/sources.list"
  apt_options=(-o "Dir::Etc::SourceList=$apt/sources.list" -o "Dir::Etc::SourceParts=$apt/sources.list.d"
               -o "Dir::State::Lists=$apt/lists" -o "Dir::Cache=$apt/cache")
fi
if [[ ! -f "$srcdir/cmake/CMakeLists.txt" ]]; then
  if [[ "$suite" == system ]]; then
    # The deb-src entry comes from fetch_lammps_source.sh (run by setup.sh).
    bash "$here/cmake/fetch_lammps_source.sh" "$here/.cache/lammps-src" >&2
  elif ! apt-cache "${apt_options[@]}" showsrc lammps 2>/dev/null | grep -q "^Version: $src_version\$"; then
    echo "build-lammps.sh: reading trixie's source index (private apt configuration in $apt)" >&2
    apt-get "${apt_options[@]}" update -q >"$cache/apt-update.log" 2>&1 || {
      cat "$cache/apt-update.log" >&2; echo "build-lammps.sh: apt-get update of trixie's sources failed" >&2; exit 1; }
  fi
  work="$(mktemp -d "$cache/dl.XXXXXX")"
  trap 'rm -rf "$work"' EXIT
  echo "build-lammps.sh: fetching and unpacking Debian's lammps $src_version source (80-130 MB)" >&2
  # apt-get source unpacks with Debian's patches applied, as Debian built it.
  if ! ( cd "$work" && apt-get "${apt_options[@]}" source -q "lammps=$src_version" >/dev/null 2>"$work/apt.log" ); then
    # The archive answers 404 for trixie's lammps .dsc (measured December
    # 2026) while it serves the tarballs that .dsc lists, which apt-get source
    # has then already fetched and checked. Take those (fetching any that is
    # missing, with the SHA256 of the signed source index, which apt-helper
    # checks), then unpack as dpkg-source does for format 3.0 (quilt): orig,
    # debian/, the patches of debian/patches/series in order.
    echo "build-lammps.sh: apt-get source failed ($(grep -m1 '^E:' "$work/apt.log" || true)); unpacking the tarballs the source index lists" >&2
    apt-cache "${apt_options[@]}" showsrc lammps 2>/dev/null |
      awk -v v="$src_version" '/^Package:/ {p = 0} /^Version:/ {p = ($2 == v)}
        p && /^Directory:/ {print "dir", $2}
        p && /^Checksums-Sha256:/ {c = 1; next} c && /^ / {if (p) print "file", $1, $3; next} {c = 0}' > "$work/files"
    pool=$(awk '$1 == "dir" {print $2; exit}' "$work/files")
    orig="" debian=""
    while read -r _ sum file; do
      case "$file" in *.orig.tar.*) orig="$file" ;; *.debian.tar.*) debian="$file" ;; *) continue ;; esac
      [[ -f "$work/$file" && "$(sha256sum < "$work/$file")" == "$sum "* ]] && continue
      /usr/lib/apt/apt-helper download-file "http://deb.debian.org/debian/$pool/$file" "$work/$file" "SHA256:$sum" \
        >>"$work/apt.log" 2>&1 || { cat "$work/apt.log" >&2; echo "build-lammps.sh: download of $file failed" >&2; exit 1; }
    done < <(grep '^file ' "$work/files")
    [[ -n "$orig" && -n "$debian" ]] || {
      cat "$work/files" >&2; echo "build-lammps.sh: the source index lists no orig and debian tarballs" >&2; exit 1; }
    mkdir -p "$work/orig"
    tar -xf "$work/$orig" -C "$work/orig"
    unpacked=$(find "$work/orig" -mindepth 1 -maxdepth 1 -type d | head -n1)
    mv "$unpacked" "$work/lammps-$src_version"
    tar -xf "$work/$debian" -C "$work/lammps-$src_version"
    ( cd "$work/lammps-$src_version"
      while read -r patch options; do
        [[ -z "$patch" || "$patch" == \#* ]] && continue
        patch -s ${options:--p1} < "debian/patches/$patch" || {
          echo "build-lammps.sh: Debian's patch $patch does not apply" >&2; exit 1; }
      done < debian/patches/series ) || exit 1
  fi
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
jobs="${BAGNOLD_LAMMPS_BUILD_JOBS:-$(nproc)}"
echo "build-lammps.sh: compiling with $jobs jobs (3-4 min with one; log $cache/build.log)" >&2
cmake --build "$builddir" --parallel "$jobs" >"$cache/build.log" 2>&1 || {
  tail -n 30 "$cache/build.log" >&2; echo "build-lammps.sh: build failed ($cache/build.log)" >&2; exit 1; }
cmake --install "$builddir" >"$cache/install.log" 2>&1 || {
  tail -n 30 "$cache/install.log" >&2; echo "build-lammps.sh: install failed" >&2; exit 1; }
[[ "$("$lmp" -h)" == *PLUGIN* ]] || { echo "build-lammps.sh: $lmp lacks the PLUGIN package" >&2; exit 1; }
echo "$recipe" > "$cache/RECIPE.tmp" && mv "$cache/RECIPE.tmp" "$cache/RECIPE"
echo "build-lammps.sh: built LAMMPS $src_version in $(( ($(date +%s) - start) / 60 )) min $(( ($(date +%s) - start) % 60 )) s" >&2
echo "$lmp"
