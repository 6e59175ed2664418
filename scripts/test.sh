#!/usr/bin/env bash
# Set up (idempotent), build, and run the default test suite: every test but
# those labelled `slow`. Extra arguments go to ctest (e.g. -L unit, -R Theory).
#   scripts/test.sh              default suite
#   BAGNOLD_TEST_ALL=1 scripts/test.sh   include slow tests
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build_dir="${BAGNOLD_BUILD_DIR:-$here/build}"
"$here/scripts/setup.sh"
exclude=(-LE slow)
[[ "${BAGNOLD_TEST_ALL:-0}" == 1 ]] && exclude=()
cd "$build_dir"
ctest --output-on-failure --parallel "$(nproc)" "${exclude[@]}" "$@"
