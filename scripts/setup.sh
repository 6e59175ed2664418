#!/usr/bin/env bash
# Install every Debian package bagnold needs, then configure and build.
# Idempotent; meant for a fresh Debian bookworm machine, run as root.
#   scripts/setup.sh            install packages + build (Release) into build/
#   scripts/setup.sh --deps     install packages only
#   scripts/setup.sh --lammps-from-source
#                               also build LAMMPS with PLUGIN from Debian's source
#                               (scripts/build-lammps.sh; cached, ~7 min once)
set -euo pipefail

here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build_dir="${BAGNOLD_BUILD_DIR:-$here/build}"
deps_only=0
lammps_from_source=0
for arg in "$@"; do
  case "$arg" in
    --deps) deps_only=1 ;;
    --lammps-from-source) lammps_from_source=1 ;;
    -h|--help) sed -n '2,9p' "$0"; exit 0 ;;
    *) echo "setup.sh: unknown argument '$arg' (valid: --deps, --lammps-from-source, --help)" >&2; exit 2 ;;
  esac
done

packages=(
  build-essential cmake ninja-build pkg-config dpkg-dev
  lammps liblammps-dev liggghts libliggghts-dev openmpi-bin libopenmpi-dev
  libeigen3-dev libhdf5-dev hdf5-tools
  libcli11-dev nlohmann-json3-dev libfmt-dev libtomlplusplus-dev
  googletest libgtest-dev libgmock-dev libbenchmark-dev
  python3 python3-matplotlib python3-numpy python3-h5py
)

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if ((${#missing[@]})); then
  if [[ $(id -u) -ne 0 ]]; then
    echo "setup.sh: missing Debian packages: ${missing[*]}" >&2
    echo "setup.sh: run as root (or: sudo apt-get install ${missing[*]})" >&2
    exit 1
  fi
  if ! command -v apt-get >/dev/null; then
    echo "setup.sh: apt-get not found; bagnold expects Debian bookworm" >&2; exit 1
  fi
  echo "setup.sh: installing ${#missing[@]} packages: ${missing[*]}"
  export DEBIAN_FRONTEND=noninteractive
  apt-get update -q
  apt-get install -y -q --no-install-recommends "${missing[@]}"
fi

# LAMMPS' internal headers (bundled fmt, command.h, neigh_request.h, GRANULAR)
# come from Debian's source package of the installed version; see cmake/FetchLammpsSource.sh.
bash "$here/cmake/fetch_lammps_source.sh" "${BAGNOLD_LAMMPS_SRC_CACHE:-$here/.cache/lammps-src}"

((lammps_from_source)) && "$here/scripts/build-lammps.sh" >/dev/null
((deps_only)) && exit 0

cmake -S "$here" -B "$build_dir" -G Ninja -DCMAKE_BUILD_TYPE=Release
cmake --build "$build_dir" --parallel "$(nproc)"
echo "setup.sh: built into $build_dir"
