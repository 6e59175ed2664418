#!/usr/bin/env bash
# Fetch Debian's source package of the *installed* lammps version and unpack it
# into a cache folder, so the plugin can compile against the headers that
# liblammps-dev does not ship (bundled fmt v7, command.h, neigh_request.h,
# GRANULAR internals). Never committed: the cache lives under .cache/ (git-ignored).
#
#   fetch_lammps_source.sh CACHE_DIR
# On success CACHE_DIR/src is LAMMPS' src/ tree and CACHE_DIR/VERSION holds the
# Debian version it came from. Re-running with the same version does nothing.
set -euo pipefail
cache="${1:?usage: fetch_lammps_source.sh CACHE_DIR}"

if ! version=$(dpkg-query -W -f='${Version}' liblammps-dev 2>/dev/null) || [[ -z "$version" ]]; then
  echo "fetch_lammps_source: liblammps-dev is not installed (run scripts/setup.sh --deps)" >&2
  exit 1
fi
if [[ -f "$cache/VERSION" && "$(cat "$cache/VERSION")" == "$version" && -f "$cache/src/fmt/format.h" ]]; then
  exit 0
fi

# Binary NMUs (+b2) share the source of the version without the suffix.
src_version="${version%+b[0-9]*}"
echo "fetch_lammps_source: fetching Debian source of lammps $src_version (~80 MB, once)"

if ! apt-cache showsrc lammps 2>/dev/null | grep -q "^Version: $src_version\$"; then
  if [[ $(id -u) -ne 0 ]]; then
    echo "fetch_lammps_source: no deb-src entry for lammps $src_version; as root, run scripts/setup.sh (it adds one)" >&2
    exit 1
  fi
  list=/etc/apt/sources.list.d/bagnold-deb-src.sources
  cat > "$list" <<SRC
Types: deb-src
URIs: http://deb.debian.org/debian
Suites: bookworm bookworm-updates
Components: main
Signed-By: /usr/share/keyrings/debian-archive-keyring.gpg
SRC
  apt-get update -q >/dev/null
fi

work="$(mktemp -d "${TMPDIR:-/tmp}/bagnold-lammps-src.XXXXXX")"
trap 'rm -rf "$work"' EXIT
( cd "$work" && apt-get source --download-only -q "lammps=$src_version" >/dev/null )
orig=$(ls "$work"/lammps_*.orig.tar.* 2>/dev/null | head -n1)
if [[ -z "$orig" ]]; then
  echo "fetch_lammps_source: apt-get source gave no orig tarball for lammps $src_version" >&2
  exit 1
fi
mkdir -p "$work/unpack"
# Only src/ is needed: keeps the cache ~30 MB instead of ~400 MB unpacked.
tar -xf "$orig" -C "$work/unpack" --wildcards '*/src/*'
top=$(find "$work/unpack" -mindepth 1 -maxdepth 1 -type d | head -n1)
[[ -f "$top/src/fmt/format.h" && -f "$top/src/command.h" && -f "$top/src/neigh_request.h" ]] || {
  echo "fetch_lammps_source: unpacked source lacks fmt/format.h, command.h or neigh_request.h" >&2; exit 1; }

mkdir -p "$cache"
rm -rf "$cache/src.new"
mv "$top/src" "$cache/src.new"
rm -rf "$cache/src"
mv "$cache/src.new" "$cache/src"
echo "$version" > "$cache/VERSION.tmp" && mv "$cache/VERSION.tmp" "$cache/VERSION"
echo "fetch_lammps_source: LAMMPS $src_version headers in $cache/src"
