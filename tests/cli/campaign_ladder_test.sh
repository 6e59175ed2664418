#!/usr/bin/env bash
# A stiffness ladder in a campaign: the stage at 2e6 starts only once the 2e5
# run below it has finished and left its restart, continues that state
# (its result names the restart's fingerprint), and a re-run skips both. A
# stage whose lower stage changed since is run again; a stage above a failed
# one fails without running; the Slurm job of a stage waits for the job below.
# The re-runs are made to fail at once (BAGNOLD_LMP=/bin/false), which shows
# they were started, not skipped.
set -euo pipefail
bagnold="$1"
source "$(dirname "$0")/lib.sh"
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
{ name_toml ladder-test
  ladder_toml "2e5, 2e6" "dt_fraction = [50, 20]" "t_equil_first = 0.5" "t_equil = 0.5" "t_sample = 15" \
    "t_sample_first = 15"; } > "$work/p.toml"
out="$work/res"
low=chute_lammps_theta24_kn2e5
high=chute_lammps_theta24_kn2e6_from2e5
fail() { echo "$1"; cat "$2"; exit 1; }

"$bagnold" campaign --preset "$work/p.toml" --out "$out" --jobs 2 >"$work/run.log" 2>&1 || fail "ladder campaign failed" "$work/run.log"
# With two job slots the stage still waits for the run below it.
done_low=$(grep -n "\] $low: steady\|\] $low: accelerating\|\] $low: transient" "$work/run.log" | cut -d: -f1)
start_high=$(grep -n "$high: started" "$work/run.log" | cut -d: -f1)
[[ -n "$done_low" && -n "$start_high" && "$start_high" -gt "$done_low" ]] || fail "stage started before the run below it ended" "$work/run.log"
for id in $low $high; do
  [[ -s "$out/work/$id.restart" ]] || fail "no restart kept for $id" "$work/run.log"
done
/usr/bin/python3 - "$out/$high.h5" "$out/work/$low.restart" <<'PY' || exit 1
import sys, h5py
def fnv(path):
    h = 14695981039346656037
    for b in open(path, "rb").read():
        h = ((h ^ b) * 1099511628211) & 0xFFFFFFFFFFFFFFFF
    return "%016x" % h
with h5py.File(sys.argv[1], "r") as f:
    p = f["parameters"].attrs
    s = lambda v: v.decode() if isinstance(v, bytes) else str(v)
    assert float(p["kn"]) == 2e6 and float(p["kn_from"]) == 2e5 and float(p["kn_start"]) == 2e5, dict(p)
    assert float(p["dt_fraction"]) == 20, p["dt_fraction"]
    assert s(p["restart_in_fingerprint"]) == fnv(sys.argv[2]), "stage does not name the restart it continued"
    assert s(f.attrs["status"]) in ("steady", "accelerating", "transient"), f.attrs["status"]
    assert "block_Z" in f["series"] and len(f["series"]["block_Z"][()]) == 5, list(f["series"])
PY

# A kept restart names its chute (sidecar JSON): a stage of another angle,
# geometry or starting stiffness is refused before LAMMPS starts.
expect_refused() {  # message, then bagnold chute arguments
  local msg="$1"; shift
  local rc=0
  "$bagnold" chute --kn 2e6 --restart-in "$out/work/$low.restart" "$@" >"$work/refused.log" 2>&1 || rc=$?
  [[ $rc -eq 2 ]] || fail "expected exit 2 for: $*" "$work/refused.log"
  grep -qF -- "$msg" "$work/refused.log" || fail "expected '$msg'" "$work/refused.log"
}
expect_refused "holds a chute at theta = 24 deg, not --theta 23" --preset quick --theta 23 --kn-from 2e5
expect_refused "holds a chute of geometry 'quick', not --preset narrow" --preset narrow --theta 24 --kn-from 2e5
expect_refused "holds a chute at k_n = 200000, not --kn-from 1e+06" --preset quick --theta 24 --kn-from 1e6

"$bagnold" campaign --preset "$work/p.toml" --out "$out" --jobs 2 >"$work/again.log" 2>&1 || fail "re-run failed" "$work/again.log"
grep -q "2 runs (2 complete, skipped)" "$work/again.log" || fail "complete ladder not skipped" "$work/again.log"

# The stage as if it had continued another state of the run below.
/usr/bin/python3 - "$out/$high.h5" <<'PY'
import sys, h5py
with h5py.File(sys.argv[1], "r+") as f:
    f["parameters"].attrs["restart_in_fingerprint"] = b"0123456789abcdef"
PY
status=0
BAGNOLD_LMP=/bin/false "$bagnold" campaign --preset "$work/p.toml" --out "$out" --jobs 2 >"$work/stale.log" 2>&1 || status=$?
grep -q "$high: the stage it continues has changed since: run again" "$work/stale.log" || fail "changed lower stage not detected" "$work/stale.log"
grep -q "$high: started" "$work/stale.log" || fail "stale stage not started" "$work/stale.log"
[[ $status -ne 0 ]] || fail "a failed stage should make the campaign exit non-zero" "$work/stale.log"

# The run below fails: the stage above it is recorded as failed without running.
rm "$out/$low.h5"
status=0
BAGNOLD_LMP=/bin/false "$bagnold" campaign --preset "$work/p.toml" --out "$out" --jobs 2 >"$work/low.log" 2>&1 || status=$?
[[ $status -ne 0 ]] || fail "failed ladder should exit non-zero" "$work/low.log"
grep -q "$high: failed: the stage it continues, $low, failed" "$work/low.log" || fail "stage above a failed one not recorded" "$work/low.log"
if grep -q "$high: started" "$work/low.log"; then fail "stage above a failed one was started" "$work/low.log"; fi

# Slurm: the stage's job depends on the job of the run below.
"$bagnold" campaign --preset "$work/p.toml" --out "$work/sres" --emit slurm "$work/jobs" >/dev/null
[[ -d "$work/sres/logs" ]] || { echo "emit did not create the logs folder Slurm writes into"; exit 1; }
grep -q "sbatch --parsable --dependency=afterok:\$j_0 --kill-on-invalid-dep=yes runs/$high.sh" "$work/jobs/submit.sh" \
  || { echo "stage job does not wait for the job below"; cat "$work/jobs/submit.sh"; exit 1; }
echo "ok"
