#!/usr/bin/env bash
# A campaign skips a complete chute result written with the current deck and
# runs again one written with another version of the deck (its recorded
# deck_fingerprint differs). The re-run is made to fail at once
# (BAGNOLD_LMP=/bin/false), which shows it was started, not skipped.
set -euo pipefail
bagnold="$1"
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
cat > "$work/p.toml" <<'TOML'
name = "stale-test"
[chute]
geometry = "quick"
theta = [24]
kn = [2e5]
TOML
out="$work/res"
mkdir -p "$out"
id=chute_lammps_theta24_kn2e5
# A real (short) chute result with the current deck's fingerprint.
"$bagnold" chute --theta 24 --kn 2e5 --preset quick --t-equil 0.5 --t-sample 15 --out "$out/$id.h5" \
  --format json >"$work/chute.json" 2>"$work/chute.err" || { cat "$work/chute.err"; exit 1; }
"$bagnold" campaign --preset "$work/p.toml" --out "$out" --jobs 1 >"$work/same.log" 2>&1
grep -q "1 run (1 complete, skipped)" "$work/same.log" || { echo "current-deck result not skipped"; cat "$work/same.log"; exit 1; }
# The same result as if written by another deck version.
/usr/bin/python3 - "$out/$id.h5" <<'PY'
import sys, h5py
with h5py.File(sys.argv[1], "r+") as f:
    f["parameters"].attrs["deck_fingerprint"] = b"0123456789abcdef"
PY
status=0
BAGNOLD_LMP=/bin/false "$bagnold" campaign --preset "$work/p.toml" --out "$out" --jobs 1 >"$work/stale.log" 2>&1 || status=$?
grep -q "$id: result is from another version of the chute deck: run again" "$work/stale.log" || { echo "stale result not detected"; cat "$work/stale.log"; exit 1; }
grep -q "$id: started" "$work/stale.log" || { echo "stale run not started"; cat "$work/stale.log"; exit 1; }
[[ $status -ne 0 ]] || { echo "the failed re-run should make the campaign exit non-zero"; cat "$work/stale.log"; exit 1; }
echo "ok"
