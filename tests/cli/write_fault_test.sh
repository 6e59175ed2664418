#!/usr/bin/env bash
# Faults of the machine while bagnold writes. Each write refused by the system
# ends in exit 1 with a message naming the file and the system's cause, the
# files that were there keep their bytes, and no temporary is left:
#   file-size  RLIMIT_FSIZE (ulimit -f, no privilege needed; SIGXFSZ left at
#              its default, which would kill a process that does not ignore it)
#              at an ED result, an ED checkpoint, a campaign's summary and
#              an ED chute's --dump (streamed frame by frame: the run stops
#              at the first frame that does not fit, the previous dump kept,
#              no .part left): "File too large";
#   disk-full  the same three on a small tmpfs filled to the brim, and a
#              chute's --restart-out (LAMMPS, when bagnold-lmp is built):
#              "No space left on device"; a campaign whose disk fills while
#              an ED run goes stops naming the run, keeps its checkpoint and,
#              with room again, resumes from it. Needs a mount namespace of its own
#              (unshare -m, CAP_SYS_ADMIN): skipped (77) without;
#   read-only  a campaign whose folder is made read-only while a run is
#              going (the campaign run as the unprivileged user nobody, the
#              folder chmod a-w: root would ignore the permission bits): it
#              stops naming the file and "Permission denied", keeps the runs
#              done and the running run's checkpoint, and once the folder is
#              writable again resumes to the summary an uninterrupted
#              campaign writes. Needs root to switch users: skipped (77) without.
set -euo pipefail
mode="$1"
bagnold="$2"
lammps="${3:-}"
source "$(dirname "$0")/lib.sh"

if [[ $mode == disk-full && -z "${BAGNOLD_FAULT_NS:-}" ]]; then
  unshare --mount --propagation private true 2>/dev/null \
    || { echo "SKIP: no mount namespace here (unshare -m needs CAP_SYS_ADMIN)"; exit 77; }
  BAGNOLD_FAULT_NS=1 exec unshare --mount --propagation private "$0" "$@"
fi
if [[ $mode == read-only ]]; then
  [[ $(id -u) -eq 0 ]] && command -v setpriv >/dev/null || { echo "SKIP: needs root and setpriv to run as nobody"; exit 77; }
fi

work="$(mktemp -d)"
chmod 0755 "$work"
cleanup() {
  [[ -n "${campaign_pid:-}" ]] && kill -9 "$campaign_pid" 2>/dev/null
  mountpoint -q "$work/small" 2>/dev/null && umount "$work/small"
  rm -rf "$work"
}
trap cleanup EXIT
fail() { echo "FAIL: $1"; [[ -n "${2:-}" && -f "$2" ]] && cat "$2"; exit 1; }

ed_args=(ed --phi 0.30 --n 256 --equilibrate 200 --average 1000 --seed 3)
files_of() { (cd "$1" && find . -type f ! -name fill -print0 | sort -z | xargs -0 -r sha256sum); }

# expect_fault CAUSE NAMED DIR CMD...: CMD exits 1, its stderr names NAMED and
# CAUSE; DIR's files keep their bytes (the filler apart); no temporary in DIR.
expect_fault() {
  local cause="$1" named="$2" dir="$3"
  shift 3
  local before after rc=0
  before="$(files_of "$dir")"
  "$@" >"$work/fault.out" 2>"$work/fault.err" || rc=$?
  [[ $rc -eq 1 ]] || fail "exit $rc (expected 1) from: $*" "$work/fault.err"
  grep -qF -- "$named" "$work/fault.err" || fail "the message does not name $named" "$work/fault.err"
  grep -qF -- "$cause" "$work/fault.err" || fail "the message does not say '$cause'" "$work/fault.err"
  after="$(files_of "$dir")"
  [[ "$before" == "$after" ]] || { diff <(echo "$before") <(echo "$after"); fail "files in $dir changed: $*"; }
  local left
  left="$(find "$dir" -name '*.tmp*')"
  [[ -z "$left" ]] || fail "temporaries left: $left"
  echo "ok: $(grep -m1 -F -- "$cause" "$work/fault.err")"
}

# The previous files of each write: an ED result and checkpoint, a campaign's
# summary (two ED runs and their report).
make_previous() {
  local dir="$1"
  "$bagnold" "${ed_args[@]}" --out "$dir/r.h5" --checkpoint "$dir/c.ckpt" --checkpoint-every 500 >/dev/null
  { name_toml fault-test; ed_toml 1000; } > "$work/p.toml"
  "$bagnold" campaign --preset "$work/p.toml" --out "$dir/camp" --jobs 2 --report >"$work/camp.log" 2>&1 \
    || fail "campaign failed" "$work/camp.log"
  [[ -s "$dir/camp/summary.csv" && -s "$dir/r.h5" && -s "$dir/c.ckpt" ]] || fail "previous files missing"
}

case "$mode" in
file-size)
  dir="$work/f"
  mkdir -p "$dir"
  make_previous "$dir"
  limit() { local kb="$1"; shift; bash -c 'ulimit -f "$0"; exec "$@"' "$kb" "$@"; }
  expect_fault "File too large" "$dir/r.h5" "$dir" limit 8 "$bagnold" "${ed_args[@]}" --out "$dir/r.h5"
  expect_fault "File too large" "$dir/c.ckpt" "$dir" limit 8 "$bagnold" "${ed_args[@]}" --out "$work/elsewhere.h5" \
    --checkpoint "$dir/c.ckpt" --checkpoint-every 500
  # ulimit counts whole KiB: the summary.csv of two runs (~0.5 KiB) fits, summary.h5 does not.
  expect_fault "File too large" "$dir/camp/summary.h5" "$dir" limit 1 "$bagnold" campaign --preset "$work/p.toml" \
    --out "$dir/camp" --report
  chute_ed=(chute --engine ed --theta 24 --kn 2e5 --preset quick --t-equil 0.5 --t-sample 12 --dump 4)
  "$bagnold" "${chute_ed[@]}" --out "$dir/chute.h5" >"$work/chute.log" 2>&1 || fail "ED chute failed" "$work/chute.log"
  [[ -s "$dir/chute.dump" ]] || fail "the ED chute wrote no dump" "$work/chute.log"
  # A frame of the quick chute is ~70 kB: the first one does not fit in 8 KiB.
  expect_fault "File too large" "$dir/chute.dump" "$dir" limit 8 "$bagnold" "${chute_ed[@]}" --out "$dir/chute.h5"
  grep -qF "cannot write the frame at t = 0 tau" "$work/fault.err" || fail "the message does not name the frame" "$work/fault.err"
  [[ -z "$(find "$dir" -name '*.part')" ]] || fail "a .part was left: $(find "$dir" -name '*.part')"
  ;;
disk-full)
  dir="$work/small"
  mkdir -p "$dir"
  mount -t tmpfs -o size=4m tmpfs "$dir"
  make_previous "$dir"
  if [[ -n "$lammps" ]]; then
    chute=(chute --theta 24 --kn 2e5 --preset quick --t-equil 0.5 --t-sample 12 --restart-out "$dir/c.restart")
    "$bagnold" "${chute[@]}" --out "$dir/c.h5" >"$work/chute.log" 2>&1 || fail "chute failed" "$work/chute.log"
  fi
  # Full but for `free` bytes (tmpfs counts whole pages).
  fill() { rm -f "$dir/fill"; dd if=/dev/zero of="$dir/fill" bs=4k 2>/dev/null || true; [[ $1 -eq 0 ]] || truncate -s -"$1" "$dir/fill"; }
  fill 0
  expect_fault "No space left on device" "$dir/r.h5" "$dir" "$bagnold" "${ed_args[@]}" --out "$dir/r.h5"
  # Room for the schedule's sidecar (one page), not for the checkpoint.
  fill 8192
  expect_fault "No space left on device" "$dir/c.ckpt" "$dir" "$bagnold" "${ed_args[@]}" --out "$work/elsewhere.h5" \
    --checkpoint "$dir/c.ckpt" --checkpoint-every 500
  fill 0
  expect_fault "No space left on device" "$dir/camp/summary.csv" "$dir" "$bagnold" campaign --preset "$work/p.toml" \
    --out "$dir/camp" --report
  if [[ -n "$lammps" ]]; then
    expect_fault "No space left on device" "$dir/c.restart" "$dir" "$bagnold" "${chute[@]}" --out "$work/elsewhere-chute.h5"
  fi
  # A campaign whose disk fills while an ED run goes: it stops naming the run
  # and the cause, the run keeps its checkpoint (never set aside as .failed:
  # the run did not refuse it), and with room again resumes from it.
  rm -f "$dir/fill"
  { name_toml full-test; printf '[ed]\nphi = [0.30]\nn = [256]\nequilibrate = 200\naverage = 12000\nseed = 3\n'; } > "$work/q.toml"
  "$bagnold" campaign --preset "$work/q.toml" --out "$dir/full" --jobs 1 >"$work/full.log" 2>&1 &
  campaign_pid=$!
  wait_for "$dir/full/work/ed_phi0.300_n256.ckpt" "$campaign_pid" || fail "the run wrote no checkpoint" "$work/full.log"
  fill 0
  rc=0; wait "$campaign_pid" || rc=$?
  campaign_pid=""
  [[ $rc -eq 1 ]] || fail "campaign on a full disk: exit $rc, expected 1" "$work/full.log"
  grep -q "run ed_phi0.300_n256 failed (.*No space left on device" "$work/full.log" || fail "run and cause not named" "$work/full.log"
  [[ -f "$dir/full/work/ed_phi0.300_n256.ckpt" && -z "$(find "$dir/full" -name '*.failed' -o -name '*.tmp*')" ]] \
    || fail "checkpoint set aside or temporary left: $(ls "$dir/full/work")" "$work/full.log"
  echo "ok: $(grep -m1 'cannot be recorded' "$work/full.log" | cut -c1-200)..."
  rm "$dir/fill"
  "$bagnold" campaign --preset "$work/q.toml" --out "$dir/full" --jobs 1 >"$work/full2.log" 2>&1 \
    || fail "resume with room again failed" "$work/full2.log"
  grep -q "ed_phi0.300_n256: started from its checkpoint" "$work/full2.log" || fail "did not resume its checkpoint" "$work/full2.log"
  echo "ok: resumed from its checkpoint once there was room"
  # Room again: the same writes succeed.
  "$bagnold" campaign --preset "$work/p.toml" --out "$dir/camp" --report >"$work/again.log" 2>&1 \
    || fail "campaign on a disk with room again failed" "$work/again.log"
  ;;
read-only)
  { name_toml readonly-test; ed_toml 12000; } > "$work/p.toml"
  chmod 0644 "$work/p.toml"
  as_nobody() { setpriv --reuid=nobody --regid=nogroup --clear-groups "$@"; }
  "$bagnold" campaign --preset "$work/p.toml" --out "$work/ref" --jobs 1 >"$work/ref.log" 2>&1 \
    || fail "uninterrupted campaign failed" "$work/ref.log"
  out="$work/ro"
  mkdir -p "$out"
  chown nobody "$out"
  as_nobody "$bagnold" campaign --preset "$work/p.toml" --out "$out" --jobs 1 >"$work/first.log" 2>&1 &
  campaign_pid=$!
  wait_for "$out/work/ed_phi0.350_n256.ckpt" "$campaign_pid" || fail "the second run wrote no checkpoint" "$work/first.log"
  [[ -f "$out/ed_phi0.300_n256.h5" ]] || fail "first run not done before the second's checkpoint" "$work/first.log"
  chmod a-w "$out" "$out/work" "$out/logs"
  # The results and work files; the run's log, open before, still grows.
  before="$(files_of "$out" | grep -v ' ./logs/')"
  rc=0; wait "$campaign_pid" || rc=$?
  campaign_pid=""
  [[ $rc -eq 1 ]] || fail "campaign in a read-only folder: exit $rc, expected 1" "$work/first.log"
  grep -q "Permission denied" "$work/first.log" || fail "no cause named" "$work/first.log"
  grep -qF "$out/" "$work/first.log" || fail "no file named" "$work/first.log"
  grep -q "run ed_phi0.350_n256 failed (.*) and its failure cannot be recorded" "$work/first.log" \
    || fail "the failed run is not named" "$work/first.log"
  echo "ok: $(grep -m1 'Permission denied' "$work/first.log")"
  after="$(files_of "$out" | grep -v ' ./logs/')"
  [[ "$before" == "$after" ]] || { diff <(echo "$before") <(echo "$after"); fail "files changed in the read-only folder"; }
  [[ -z "$(find "$out" -name '*.tmp*' -o -name '*.failed')" ]] || fail "temporary or set-aside checkpoint left: $(find "$out")"
  [[ ! -f "$out/ed_phi0.350_n256.h5" ]] || fail "second run done: the folder was not read-only in time"
  chmod u+w "$out" "$out/work" "$out/logs"
  as_nobody "$bagnold" campaign --preset "$work/p.toml" --out "$out" --jobs 1 --report >"$work/second.log" 2>&1 \
    || fail "resume once writable failed" "$work/second.log"
  grep -q "2 runs (1 complete, skipped)" "$work/second.log" || fail "no skip" "$work/second.log"
  grep -q "ed_phi0.350_n256: started from its checkpoint" "$work/second.log" || fail "did not resume the checkpoint" "$work/second.log"
  "$bagnold" report "$work/ref" --no-figures >/dev/null
  "$bagnold" report "$out" --no-figures >/dev/null
  cmp "$work/ref/summary.csv" "$out/summary.csv" || fail "summary.csv differs from an uninterrupted campaign's"
  echo "ok: resumed once writable; summary.csv identical to the uninterrupted campaign's"
  ;;
*) fail "unknown mode $mode" ;;
esac
echo "write faults ($mode): every write refused cleanly"
