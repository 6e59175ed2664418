#!/usr/bin/env bash
# bagnold ed --resume K.ckpt without --checkpoint-every keeps the checkpoint
# schedule the run was started with (its sidecar K.ckpt.json), so a second
# kill loses at most one interval, not everything since the first checkpoint:
# the resumed run writes the checkpoint again (here: at least at its end).
set -euo pipefail
bagnold="$1"
source "$(dirname "$0")/lib.sh"
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
ckpt="$work/run.ckpt"
setsid "$bagnold" ed --phi 0.30 --n 256 --equilibrate 200 --average 20000 --checkpoint-every 300 \
  --checkpoint "$ckpt" --format json >"$work/first.json" 2>"$work/first.err" &
leader=$!
wait_for "$ckpt" "$leader" || { echo "no checkpoint written"; cat "$work/first.err"; exit 1; }
kill_group "$leader"
[[ -f "$ckpt.json" ]] || { echo "no schedule recorded beside the checkpoint"; ls "$work"; exit 1; }
first=$(stat -c %Y%N "$ckpt"; md5sum < "$ckpt")
"$bagnold" ed --resume "$ckpt" --format json >"$work/second.json" 2>"$work/second.err" || { cat "$work/second.err"; exit 1; }
grep -q '"status": "complete"' "$work/second.json" || { echo "resumed run did not complete"; cat "$work/second.json"; exit 1; }
second=$(stat -c %Y%N "$ckpt"; md5sum < "$ckpt")
[[ "$first" != "$second" ]] || { echo "the resumed run wrote no checkpoint: its schedule was lost"; exit 1; }
# A --checkpoint without any schedule is refused, not ignored.
status=0
"$bagnold" ed --checkpoint "$work/x.ckpt" --equilibrate 10 --average 10 >"$work/third.log" 2>&1 || status=$?
[[ $status -eq 2 ]] && grep -q -- "--checkpoint $work/x.ckpt needs --checkpoint-every K > 0" "$work/third.log" \
  || { echo "--checkpoint without a schedule not refused"; cat "$work/third.log"; exit 1; }
# An empty file argument is refused, never replaced by a default.
for flag in --out --checkpoint --resume; do
  status=0
  "$bagnold" ed "$flag" "" --equilibrate 10 --average 10 >"$work/empty.log" 2>&1 || status=$?
  [[ $status -eq 2 ]] && grep -q -- "$flag is empty (expected a file path)" "$work/empty.log" \
    || { echo "empty $flag not refused"; cat "$work/empty.log"; exit 1; }
done
echo "ok"
