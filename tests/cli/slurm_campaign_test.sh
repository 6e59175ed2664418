#!/usr/bin/env bash
# The emitted job set on a real Slurm (a single-node one from
# scripts/slurm-local.sh; docs/cluster.md), submitted as emitted into fresh
# results folders:
#   A. two short ED runs and a two-stage chute ladder on 2 ranks (the stage
#      after the stage below, afterok) run to the merge job's report, whose
#      summary.csv is the same as the same campaign run locally (--jobs 1
#      --np 2), and whose result files agree number for number (the ED engine is
#      deterministic for a seed; two 2-rank LAMMPS runs on one grid are too).
#      While the stage runs, its 2 ranks are seen.
#   B. a job set whose chute fails (BAGNOLD_LMP=/bin/false exported to the
#      jobs) and whose long ED run is cancelled (scancel) at a checkpoint:
#      the merge reports the rest and the failure with its reason; submitted
#      again, the cancelled run resumes from its checkpoint, the complete run
#      is skipped (its file untouched), and its numbers are those of an
#      uninterrupted run.
# Skipped (exit 77) when sbatch is missing or Slurm does not start.
#   slurm_campaign_test.sh BAGNOLD [SLURM_LOCAL_SH]
set -euo pipefail
bagnold="$1"
source "$(dirname "$0")/lib.sh"
slurm_local="${2:-$(cd "$(dirname "$0")/../.." && pwd)/scripts/slurm-local.sh}"
skip() { echo "SKIP: $*"; exit 77; }
t0=$SECONDS
log() { printf '[%3d s] %s\n' $((SECONDS - t0)) "$*"; }

slurm_ready() {
  [[ "$(timeout 10 scontrol ping 2>/dev/null)" == *"is UP"* ]] || return 1
  [[ -n "$(timeout 10 sinfo -h -t idle,mixed,allocated -o %n 2>/dev/null)" ]]
}
command -v sbatch >/dev/null || skip "sbatch not found: no Slurm here (as root, scripts/slurm-local.sh installs and starts a single-node one)"
if ! slurm_ready; then
  [[ $(id -u) -eq 0 && -x "$slurm_local" ]] || skip "Slurm is not running (start it as root: scripts/slurm-local.sh)"
  BAGNOLD_SLURM_BUDGET=120 "$slurm_local" || skip "Slurm is installed but did not start within 120 s (see above)"
  slurm_ready || skip "Slurm started but has no node taking jobs (sinfo)"
fi
[[ -x /usr/bin/python3 ]] && /usr/bin/python3 -c 'import h5py' 2>/dev/null \
  || skip "/usr/bin/python3 with h5py (Debian python3-h5py, scripts/setup.sh) is needed to compare result files"

work="$(mktemp -d /tmp/bagnold-slurm-test.XXXXXX)"
# Run folders of failed chutes are kept (bagnold chute): inside $work, with the
# jobs' too (sbatch exports the environment).
export TMPDIR="$work/tmp"
mkdir -p "$TMPDIR"
# Our jobs are those whose script lies in $work: none may outlive the test.
mine() { squeue -h -o '%i %o' 2>/dev/null | awk -v w="$work/" 'index($2, w) == 1 {print $1}'; }
cleanup() {
  local ids; ids="$(mine)"
  [[ -z "$ids" ]] || { scancel $ids; log "cancelled our jobs still queued: $ids"; }
  [[ "${BAGNOLD_SLURM_TEST_KEEP:-0}" == 1 ]] && echo "kept $work" || rm -rf "$work"
}
trap cleanup EXIT
fail() {
  echo "FAIL: $*"
  for f in "$work"/*/logs/*.slurm.log; do [[ -f "$f" ]] && { echo "--- $f"; tail -n 8 "$f"; }; done
  exit 1
}

job_state() { scontrol show job "$1" 2>/dev/null | sed -n 's/.*JobState=\([A-Z_]*\).*/\1/p' | head -n 1; }
job_line() { scontrol show job "$1" 2>/dev/null | tr ' ' '\n' | grep -E '^(JobName|JobState|Reason|ExitCode|Dependency)=' | tr '\n' ' '; }
active() { case "$1" in PENDING|CONFIGURING|RUNNING|COMPLETING|SUSPENDED|REQUEUED|RESIZING) return 0 ;; *) return 1 ;; esac; }
# wait_ended JOB SECONDS [EVERY-SECOND-HOOK]
wait_ended() {
  local until=$((SECONDS + $2))
  while active "$(job_state "$1")"; do
    ((SECONDS < until)) || fail "job $1 still $(job_state "$1") after $2 s"
    [[ -z "${3:-}" ]] || $3
    sleep 1
  done
}
submit_set() {  # JOBS_DIR: submit.sh as emitted; prints the merge job's id
  local out; out="$(bash "$1/submit.sh")" || fail "submit.sh failed: $out"
  sed -n 's/^Submitted batch job \([0-9]*\).*/\1/p' <<<"$out" | tail -n 1
}
list_jobs() {  # every job of ours, with its dependency, at submission
  squeue -h -o '%i|%j|%T|%E|%o' 2>/dev/null | awk -F'|' -v w="$work/" 'index($5, w) == 1 {printf "  job %s %s %s%s\n", $1, $2, $3, ($4 == "(null)" || $4 == "") ? "" : " after " $4}'
}
# Result files of two folders, number for number: every attribute and data set
# but the wall-clock and path ones.
compare_results() {
  /usr/bin/python3 - "$@" <<'PY'
import sys, h5py, numpy as np
a_dir, b_dir, names = sys.argv[1], sys.argv[2], sys.argv[3:]
skip = {"/@created", "summary@wall_seconds", "summary@workdir", "parameters@restart_in",
        "summary@collisions_per_s", "summary@cpu_collisions_per_s"}
def items(path):
    out = {}
    with h5py.File(path) as f:
        def visit(name, obj):
            for k, v in obj.attrs.items(): out[name + "@" + k] = np.asarray(v)
            if isinstance(obj, h5py.Dataset): out[name] = np.asarray(obj[()])
        visit("/", f); f.visititems(visit)
    return out
bad = 0
for n in names:
    a, b = items(f"{a_dir}/{n}.h5"), items(f"{b_dir}/{n}.h5")
    keys = sorted((set(a) | set(b)) - skip)
    diff = [k for k in keys if k not in a or k not in b or a[k].shape != b[k].shape or
            not (np.array_equal(a[k], b[k], equal_nan=True) if a[k].dtype.kind == "f" else np.array_equal(a[k], b[k]))]
    print(f"  {n}: {len(keys)} numbers and fields, {len(diff)} differ" + (f": {diff[:6]}" if diff else " (bitwise)"))
    bad += bool(diff)
sys.exit(1 if bad else 0)
PY
}

log "Slurm: $(sinfo -V), node $(sinfo -h -o '%n %c CPUs %T' | head -n 1), work folder $work"

# ---- A: the job set against the same campaign run locally -------------------
{ name_toml slurm-test
  ed_toml 3000
  ladder_toml "2e5, 4e5" "dt_fraction = [20, 10]" "t_equil_first = 0" "t_sample_first = 12" "t_equil = 0" \
    "t_sample = 15"; } > "$work/a.toml"
runs_a=(ed_phi0.300_n256 ed_phi0.350_n256 chute_lammps_theta24_kn2e5 chute_lammps_theta24_kn4e5_from2e5)
log "A: local reference: bagnold campaign --jobs 1 --np 2"
"$bagnold" campaign --preset "$work/a.toml" --out "$work/local-a" --jobs 1 --np 2 >"$work/local-a.log" 2>&1 \
  || { cat "$work/local-a.log"; fail "local campaign failed"; }
"$bagnold" report "$work/local-a" --no-figures >/dev/null
log "A: local reference done"

"$bagnold" campaign --preset "$work/a.toml" --np 2 --out "$work/slurm-a" --emit slurm "$work/jobs-a" >/dev/null
[[ -d "$work/slurm-a/logs" ]] || fail "--emit made no $work/slurm-a/logs: Slurm could not open any job's --output"
if grep -l '^export BAGNOLD_MPIRUN' "$work"/jobs-a/runs/*.sh; then fail "a job script sets the MPI launcher"; fi
merge_a="$(submit_set "$work/jobs-a")"
[[ -n "$merge_a" ]] || fail "submit.sh printed no merge job id"
log "A: submitted with jobs-a/submit.sh:"
list_jobs
ranks_seen=0
count_stage_ranks() {
  local n; n=$(pgrep -c -f "^[^ ]*bagnold-lmp -in .*restart_in $work/slurm-a/" || true)
  ((n > ranks_seen)) && ranks_seen=$n
  return 0
}
wait_ended "$merge_a" 300 count_stage_ranks
log "A: merge job $merge_a $(job_state "$merge_a")"
for id in "${runs_a[@]}"; do
  [[ -s "$work/slurm-a/logs/$id.slurm.log" ]] || fail "job of $id left no log (could Slurm open its --output?)"
done
[[ "$(job_state "$merge_a")" == COMPLETED ]] || fail "merge job: $(job_line "$merge_a")"
[[ -s "$work/slurm-a/summary.csv" && -s "$work/slurm-a/report.md" ]] || fail "the merge wrote no summary.csv/report.md"
((ranks_seen == 2)) || fail "the ladder stage ran on $ranks_seen bagnold-lmp ranks inside its job, not 2"
log "A: the ladder stage ran on $ranks_seen ranks (bagnold-lmp processes of its job, launched by mpirun inside the allocation)"
grep -q "np,2" <(/usr/bin/python3 -c "import h5py,sys; print('np,%d' % h5py.File(sys.argv[1])['parameters'].attrs['np'])" \
  "$work/slurm-a/chute_lammps_theta24_kn2e5.h5") || fail "the chute's result file does not record 2 ranks"
diff "$work/local-a/summary.csv" "$work/slurm-a/summary.csv" >"$work/summary.diff" \
  || { cat "$work/summary.diff"; fail "summary.csv of the Slurm run differs from the local run"; }
log "A: merged summary.csv = local summary.csv ($(($(wc -l < "$work/slurm-a/summary.csv") - 1)) runs):"
awk -F, '{printf "    %-40s %-8s %-8s %-8s %-8s %-8s %s\n", $1, $4, $5, $13, $15, $19, $28}' "$work/slurm-a/summary.csv"
compare_results "$work/local-a" "$work/slurm-a" "${runs_a[@]}" || fail "result files differ from the local run's"

# ---- B: a failed job, a cancelled job and the re-submission -----------------
cat > "$work/b.toml" <<'TOML'
name = "slurm-test-resume"
[ed]
phi = [0.30]
n = [128, 512]
equilibrate = 200
average = 12000
seed = 3
[chute]
geometry = "quick"
theta = [24]
kn = [2e5]
TOML
short=ed_phi0.300_n128 long=ed_phi0.300_n512 chute=chute_lammps_theta24_kn2e5
res="$work/slurm-b"
"$bagnold" campaign --preset "$work/b.toml" --np 1 --out "$res" --emit slurm "$work/jobs-b" >/dev/null
# sbatch exports the submitting environment: every job sees BAGNOLD_LMP=/bin/false
# (as sbatch --export=ALL,BAGNOLD_LMP=/bin/false would); only the chute uses it.
merge_b1="$(BAGNOLD_LMP=/bin/false submit_set "$work/jobs-b")"
log "B: submitted with BAGNOLD_LMP=/bin/false bash jobs-b/submit.sh:"
list_jobs
job_of() { squeue -h -t all -n "bagnold-$1" -o '%i %o' | awk -v w="$work/jobs-b/" 'index($2, w) == 1 {print $1}' | sort -n | tail -n 1; }
long_job="$(job_of "$long")"
[[ -n "$long_job" ]] || fail "no job for $long"
# Cancelled at its third checkpoint (6000 of 12200 collisions per particle),
# so that a resume which redid the finished half would show in its time.
declare -A stamps=()
until ((${#stamps[@]} >= 3)) && [[ -f "$res/$short.h5" && "$(job_state "$long_job")" == RUNNING ]]; do
  active "$(job_state "$long_job")" || fail "$long ended before it could be cancelled: make it longer ($(job_line "$long_job"))"
  ((SECONDS - t0 < 540)) || fail "no third checkpoint of $long in time"
  [[ -f "$res/work/$long.ckpt" ]] && stamps["$(stat -c %y "$res/work/$long.ckpt")"]=1
  sleep 0.2
done
scancel "$long_job"
log "B: scancel $long_job ($long, running, after its checkpoint no. ${#stamps[@]}; $short complete)"
wait_ended "$long_job" 60
log "B: job $long_job $(job_state "$long_job")"
chute_job="$(job_of "$chute")"
[[ -f "$res/work/$long.ckpt" ]] || fail "the cancelled run's checkpoint is gone: $(ls "$res/work")"
wait_ended "$merge_b1" 200
[[ "$(job_state "$merge_b1")" == COMPLETED ]] || fail "first merge of B: $(job_line "$merge_b1")"
grep -q "^$short.h5,ed,ed,complete," "$res/summary.csv" || fail "merge lost the complete run: $(cat "$res/summary.csv")"
grep -q "^$chute.h5,chute,lammps,failed," "$res/summary.csv" || fail "merge does not list the failed chute: $(cat "$res/summary.csv")"
reason="$(grep "^| $chute.h5 | failed |" "$res/report.md" || true)"
[[ "$reason" == *"false exited with 1"* ]] || fail "report.md has no reason for the failed chute: $reason"
! grep -q "^$long.h5,.*,complete," "$res/summary.csv" || fail "the cancelled run is reported complete"
log "B: merge job $merge_b1 reported the rest: $(tail -n +2 "$res/summary.csv" | cut -d, -f1,4 | tr '\n' ' ')"
[[ "$(job_state "$chute_job")" == FAILED ]] || fail "the failed run's job did not end FAILED: $(job_line "$chute_job")"
log "B: chute job $chute_job: $(job_line "$chute_job")"
log "B: failure recorded with its reason: $reason"

before="$(stat -c %Y.%s "$res/$short.h5")"
merge_b2="$(BAGNOLD_LMP=/bin/false submit_set "$work/jobs-b")"
log "B: submitted again (same command):"
list_jobs
wait_ended "$merge_b2" 300
[[ "$(job_state "$merge_b2")" == COMPLETED ]] || fail "second merge of B: $(job_line "$merge_b2")"
grep -q "$long: started from its checkpoint" "$res/logs/$long.slurm.log" \
  || fail "the cancelled run did not resume from its checkpoint: $(cat "$res/logs/$long.slurm.log")"
log "B: $(grep -h 'started from its checkpoint' "$res/logs/$long.slurm.log" | sed 's/^ *//')"
grep -q "1 run (1 complete, skipped)" "$res/logs/$short.slurm.log" \
  || fail "the complete run was not skipped: $(cat "$res/logs/$short.slurm.log")"
[[ "$(stat -c %Y.%s "$res/$short.h5")" == "$before" ]] || fail "the complete run's result file was rewritten"
log "B: $short: $(grep -ho '1 run (1 complete, skipped)' "$res/logs/$short.slurm.log"), result file untouched"
grep -q "^$long.h5,ed,ed,complete," "$res/summary.csv" || fail "the resumed run is not complete: $(cat "$res/summary.csv")"
grep -q "^$chute.h5,chute,lammps,failed," "$res/summary.csv" || fail "the failed chute left the report"
log "B: merge job $merge_b2: $(tail -n +2 "$res/summary.csv" | cut -d, -f1,4 | tr '\n' ' ')"
# The resumed run against the same run uninterrupted (checkpoints are bitwise, tests/ed).
"$bagnold" campaign --preset "$work/b.toml" --out "$work/local-b" --jobs 1 --run "$long" >"$work/local-b.log" 2>&1 \
  || { cat "$work/local-b.log"; fail "local run of $long failed"; }
compare_results "$work/local-b" "$res" "$long" || fail "the resumed run differs from an uninterrupted one"
log "B: $long after the resume: $(grep -ho 'complete ([0-9]* s)' "$res/logs/$long.slurm.log"); uninterrupted, locally: $(grep -ho 'complete ([0-9]* s)' "$work/local-b.log")"
[[ -z "$(mine)" ]] || fail "jobs of ours still queued: $(mine)"
log "Slurm job sets ran as emitted: A matches the local run; B failed, cancelled, resumed and merged"
