#!/usr/bin/env bash
# A local campaign killed part-way (kill -9 of the whole process group) and run
# again loses nothing: complete runs are skipped (files untouched), the
# interrupted ED run resumes from its checkpoint, every run ends complete, and
# no half-written result file is ever taken for a complete one.
set -euo pipefail
bagnold="$1"
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
cat > "$work/p.toml" <<'TOML'
name = "resume-test"
[ed]
phi = [0.30, 0.35, 0.40]
n = [256]
equilibrate = 200
average = 15000
seed = 3
TOML
out="$work/res"
# One run at a time so that the kill lands with one complete and one running.
setsid "$bagnold" campaign --preset "$work/p.toml" --out "$out" --jobs 1 >"$work/first.log" 2>&1 &
leader=$!
for _ in $(seq 1 3000); do  # up to 300 s on a loaded machine
  [[ -f "$out/work/ed_phi0.350_n256.ckpt" ]] && break
  kill -0 "$leader" 2>/dev/null || break  # campaign ended early
  sleep 0.1
done
[[ -f "$out/ed_phi0.300_n256.h5" ]] || { echo "first run did not finish before the kill"; cat "$work/first.log"; exit 1; }
[[ -f "$out/work/ed_phi0.350_n256.ckpt" ]] || { echo "second run wrote no checkpoint"; cat "$work/first.log"; exit 1; }
kill -9 -- -"$leader" 2>/dev/null || true
wait "$leader" 2>/dev/null || true
before=$(stat -c %Y.%s "$out/ed_phi0.300_n256.h5" 2>/dev/null)
[[ ! -f "$out/ed_phi0.400_n256.h5" ]] || { echo "third run finished before the kill: test is not testing"; exit 1; }
"$bagnold" campaign --preset "$work/p.toml" --out "$out" --jobs 1 >"$work/second.log" 2>&1
grep -q "3 runs (1 complete, skipped)" "$work/second.log" || { echo "no skip"; cat "$work/second.log"; exit 1; }
grep -q "ed_phi0.350_n256: started from its checkpoint" "$work/second.log" || { echo "interrupted run did not resume"; cat "$work/second.log"; exit 1; }
after=$(stat -c %Y.%s "$out/ed_phi0.300_n256.h5")
[[ "$before" == "$after" ]] || { echo "complete run was rewritten"; exit 1; }
"$bagnold" report "$out" --no-figures >"$work/report.log"
n_complete=$(grep -c ',ed,ed,complete,' "$out/summary.csv")
[[ "$n_complete" == 3 ]] || { echo "expected 3 complete runs, got $n_complete"; cat "$out/summary.csv"; exit 1; }
ls "$out" | grep -q 'tmp-' && { echo "stale temporary file left"; ls "$out"; exit 1; }
# A third invocation does nothing.
"$bagnold" campaign --preset "$work/p.toml" --out "$out" --jobs 1 >"$work/third.log" 2>&1
grep -q "3 runs (3 complete, skipped)" "$work/third.log" || { echo "third invocation ran something"; cat "$work/third.log"; exit 1; }
echo "campaign resumed without loss"
