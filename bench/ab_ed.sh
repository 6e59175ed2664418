#!/bin/bash
# A/B of two bench_ed binaries in one run, alternating, so that both see the
# same minutes of a shared machine (docs/performance.md):
#   bench/ab_ed.sh OLD NEW ROUNDS N CASE [flags for NEW only]
# e.g. bench/ab_ed.sh /tmp/old/bench_ed build/bench/bench_ed 8 500 elastic-smooth
# Prints ns per collision (and ev/coll, stale/c) of each round, then the
# per-round median speed-up old/new and the ratio of the minima.
set -euo pipefail
if [ $# -lt 5 ]; then
  echo "usage: $0 OLD NEW ROUNDS N CASE [flags for NEW]" >&2
  exit 2
fi
old=$1 new=$2 rounds=$3 n=$4 case=$5
shift 5
state=${BENCH_STATE_DIR:-/tmp/bench_ed_state}
mkdir -p "$state"
for r in $(seq "$rounds"); do
  o=$($old --n "$n" --case "$case" --collisions 3e6 --state-dir "$state" | tail -1 | awk '{print $6, $7, $8}')
  w=$($new --n "$n" --case "$case" --collisions 3e6 --state-dir "$state" "$@" | tail -1 | awk '{print $6, $7, $8}')
  echo "$r $o $w"
done | /usr/bin/python3 -c '
import statistics as st, sys
rows = [l.split() for l in sys.stdin]
print("# round  old_ns old_ev/coll old_stale/c  new_ns new_ev/coll new_stale/c")
for r in rows: print(" ".join(r))
o = [float(r[1]) for r in rows]; w = [float(r[4]) for r in rows]
print(f"# speed-up old/new: per-round median {st.median(a / b for a, b in zip(o, w)):.3f}, "
      f"ratio of minima {min(o) / min(w):.3f} (min ns {min(o):.1f} -> {min(w):.1f}, {len(rows)} rounds)")
'
