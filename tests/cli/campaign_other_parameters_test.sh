#!/usr/bin/env bash
# A campaign never merges work made with other parameters into a run: an ED
# run killed part-way and re-run after its preset changed (another seed) starts
# afresh instead of resuming the old checkpoint (kept aside as
# <id>.ckpt.other-parameters), and a complete result made with other
# parameters is run again instead of being skipped. Each result records the
# parameters it was made with.
set -euo pipefail
bagnold="$1"
source "$(dirname "$0")/lib.sh"
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
preset() {  # seed, average
  cat > "$work/p.toml" <<TOML
name = "params-test"
[ed]
phi = [0.30]
n = [256]
equilibrate = 200
average = $2
seed = $1
TOML
}
seed_of() { /usr/bin/python3 -c "import h5py,sys; print(int(h5py.File(sys.argv[1])['parameters'].attrs['seed']))" "$1"; }
out="$work/res"
id=ed_phi0.300_n256
preset 3 30000
setsid "$bagnold" campaign --preset "$work/p.toml" --out "$out" --jobs 1 >"$work/first.log" 2>&1 &
leader=$!
wait_for "$out/work/$id.ckpt" "$leader" || { echo "the run wrote no checkpoint"; cat "$work/first.log"; exit 1; }
kill_group "$leader"
[[ ! -f "$out/$id.h5" ]] || { echo "the run finished before the kill: test is not testing"; exit 1; }

preset 4 2000
"$bagnold" campaign --preset "$work/p.toml" --out "$out" --jobs 1 >"$work/second.log" 2>&1 || { cat "$work/second.log"; exit 1; }
if grep -q "started from its checkpoint" "$work/second.log"; then echo "resumed a checkpoint of other parameters"; cat "$work/second.log"; exit 1; fi
[[ -f "$out/work/$id.ckpt.other-parameters" ]] || { echo "the old checkpoint was not set aside"; ls "$out/work"; exit 1; }
[[ "$(seed_of "$out/$id.h5")" == 4 ]] || { echo "result is not of seed 4"; exit 1; }

preset 5 2000
"$bagnold" campaign --preset "$work/p.toml" --out "$out" --jobs 1 >"$work/third.log" 2>&1 || { cat "$work/third.log"; exit 1; }
grep -q "$id: result was made with other parameters (the preset changed): run again" "$work/third.log" \
  || { echo "result of other parameters skipped"; cat "$work/third.log"; exit 1; }
[[ "$(seed_of "$out/$id.h5")" == 5 ]] || { echo "result is not of seed 5"; exit 1; }
"$bagnold" campaign --preset "$work/p.toml" --out "$out" --jobs 1 >"$work/fourth.log" 2>&1
grep -q "1 run (1 complete, skipped)" "$work/fourth.log" || { echo "same parameters not skipped"; cat "$work/fourth.log"; exit 1; }
echo "ok"
