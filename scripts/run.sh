#!/usr/bin/env bash
# Set up (idempotent: packages, LAMMPS source headers, build) and run the
# `bagnold` command line with the given arguments, e.g.
#   scripts/run.sh validate
#   scripts/run.sh theory --phi 0.56
# The set-up log goes to build/setup.log; it is shown only if set-up fails.
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build_dir="${BAGNOLD_BUILD_DIR:-$here/build}"
mkdir -p "$build_dir"
log="$build_dir/setup.log"
if [[ ! -x "$build_dir/apps/bagnold" ]]; then
  echo "bagnold: first run: installing packages and building (a few minutes; log: $log)" >&2
fi
if ! "$here/scripts/setup.sh" >"$log" 2>&1; then
  cat "$log" >&2
  echo "bagnold: set-up failed (log: $log)" >&2
  exit 1
fi
exec "$build_dir/apps/bagnold" "$@"
