#!/usr/bin/env bash
# The engine cross-check in a campaign ([liggghts] start = "lammps"): the
# LIGGGHTS run and its LAMMPS twin wait for the LAMMPS chute they start from.
# Run alone (--run) before that chute has kept its state, the LIGGGHTS run is
# recorded as failed naming its source, without starting (as a ladder stage
# is); run with it, both start after it ended, both name its restart's
# fingerprint, sample the same interval, and the report pairs them under the
# engine verdict. Refusals of a foreign state; the Slurm jobs wait for the
# source's job.
set -euo pipefail
bagnold="$1"
source "$(dirname "$0")/lib.sh"
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
{ name_toml engines-test
  ladder_toml "2e5, 2e6" "t_equil_first = 0.5" "t_sample_first = 12" "t_equil = 0.5" "t_sample = 12"
  printf '[liggghts]\ngeometry = "quick"\ntheta = [24]\nkn = [2e5]\nstart = "lammps"\nt_sample = 12\n'; } > "$work/p.toml"
out="$work/res"
src=chute_lammps_theta24_kn2e5
lig=chute_liggghts_theta24_kn2e5_from_state
lmp=chute_lammps_theta24_kn2e5_from_state
fail() { echo "$1"; cat "$2"; exit 1; }

# Alone, before its source exists: not started, failed with the reason.
status=0
"$bagnold" campaign --preset "$work/p.toml" --out "$out" --run $lig >"$work/alone.log" 2>&1 || status=$?
[[ $status -ne 0 ]] || fail "a run without its source state should fail" "$work/alone.log"
grep -q "$lig: failed: the run it starts from, $src, left no restart" "$work/alone.log" || fail "no reason naming the source" "$work/alone.log"
if grep -q "$lig: started" "$work/alone.log"; then fail "started without its source state" "$work/alone.log"; fi

# With its source and two job slots: both state runs wait for it.
"$bagnold" campaign --preset "$work/p.toml" --out "$out" --jobs 2 --run $src --run $lig --run $lmp \
  >"$work/run.log" 2>&1 || fail "campaign failed" "$work/run.log"
done_src=$(grep -n "\] $src: " "$work/run.log" | head -1 | cut -d: -f1)
for id in $lig $lmp; do
  start=$(grep -n "$id: started" "$work/run.log" | cut -d: -f1)
  [[ -n "$done_src" && -n "$start" && "$start" -gt "$done_src" ]] || fail "$id started before $src ended" "$work/run.log"
done
/usr/bin/python3 - "$out" "$src" "$lig" "$lmp" <<'PY' || exit 1
import sys, h5py
out, src, lig, lmp = sys.argv[1:]
def fnv(path):
    h = 14695981039346656037
    for b in open(path, "rb").read():
        h = ((h ^ b) * 1099511628211) & 0xFFFFFFFFFFFFFFFF
    return "%016x" % h
s = lambda v: v.decode() if isinstance(v, bytes) else str(v)
want = fnv(f"{out}/work/{src}.restart")
sampled = []
for run, engine in ((lig, "liggghts"), (lmp, "lammps")):
    with h5py.File(f"{out}/{run}.h5", "r") as f:
        p = f["parameters"].attrs
        assert s(f.attrs["status"]) != "failed", (run, s(f.attrs["status_reason"]))
        assert s(p["engine"]) == engine, dict(p)
        assert s(p["state_in_fingerprint"]) == want, (run, "does not name its source's state")
        assert float(p["t_equil"]) == 0 and float(p["t_sample"]) == 12, dict(p)
        assert "chute_from_state" in s(p["deck"]), s(p["deck"])
        sampled.append(float(f["summary"].attrs["time_sampled"]))
assert abs(sampled[0] - sampled[1]) < 1e-6, sampled
PY

"$bagnold" report "$out" --no-figures >"$work/report.log" 2>&1 || fail "report failed" "$work/report.log"
grep -q "## LIGGGHTS against LAMMPS from one state" "$out/report.md" || fail "no cross-check section" "$out/report.md"
grep -qE "\| LIGGGHTS and LAMMPS agree from one state[^|]*\| \*\*(held|not held)\*\* \| quick theta=24 kn=2e\+05, 12 tau" \
  "$out/report.md" || fail "no engine verdict on the pair" "$out/report.md"

# A state of another chute is refused before any engine starts.
cp "$out/work/$src.restart" "$work/bare.restart"
expect_refused() {  # message, then bagnold chute arguments
  local msg="$1"; shift
  local rc=0
  "$bagnold" chute --engine liggghts "$@" >"$work/refused.log" 2>&1 || rc=$?
  [[ $rc -eq 2 ]] || fail "expected exit 2 for: $*" "$work/refused.log"
  grep -qF -- "$msg" "$work/refused.log" || fail "expected '$msg'" "$work/refused.log"
}
expect_refused "holds a chute at theta = 24, not --theta 23" --state-in "$out/work/$src.restart" --preset quick --theta 23 --kn 2e5
expect_refused "holds a chute at kn = 200000, not --kn 2e+06" --state-in "$out/work/$src.restart" --preset quick --theta 24 --kn 2e6
expect_refused "holds a chute of geometry 'quick', not --preset narrow" --state-in "$out/work/$src.restart" --preset narrow --theta 24 --kn 2e5
expect_refused "no sidecar $work/bare.restart.json" --state-in "$work/bare.restart" --preset quick --theta 24 --kn 2e5

# Slurm: both state runs' jobs depend on the source's job.
"$bagnold" campaign --preset "$work/p.toml" --out "$work/sres" --emit slurm "$work/jobs" >/dev/null
for id in $lig $lmp; do
  grep -q "sbatch --parsable --dependency=afterok:\$j_0 --kill-on-invalid-dep=yes runs/$id.sh" "$work/jobs/submit.sh" \
    || { echo "$id job does not wait for its source's job"; cat "$work/jobs/submit.sh"; exit 1; }
done
echo "ok"
