#!/bin/sh
# Throughput of the paper-size chute (inputs/lammps/chute.lmp) with and without
# our diagnostics at their default sampling, in one run per rank count: the
# deck's equilibration segment runs bare LAMMPS, the measurement segment adds
# compute bagnold/coord, compute bagnold/forceratio and fix bagnold/slab
# (sampling every 0.01 tau). Prints particle-steps/s of both and the cost.
#
#   bench/chute_throughput.sh [path/to/bagnold-lmp] [ranks...]    (default ranks: 1 2)
set -eu
here=$(cd "$(dirname "$0")/.." && pwd)
lmp=${1:-$here/build/plugin/bagnold-lmp}
[ $# -gt 0 ] && shift
ranks=${*:-1 2}
tau=${BENCH_TAU:-2}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
root=""
[ "$(id -u)" = 0 ] && root="--allow-run-as-root"
for np in $ranks; do
  if [ "$np" = 1 ]; then run="$lmp"; else run="mpirun $root --oversubscribe -np $np $lmp"; fi
  (cd "$work" && $run -in "$here/inputs/lammps/chute.lmp" -log none -echo none \
      -var t_equil "$tau" -var t_sample "$tau" -var theta 24 -var kn 2e5 > "out$np.txt" 2>&1) ||
    { echo "bagnold-lmp failed on $np ranks, see $work/out$np.txt"; tail -5 "$work/out$np.txt"; exit 1; }
  # The last two "Loop time" lines: equilibration (bare), measurement (diagnostics).
  grep "^Loop time" "$work/out$np.txt" | tail -2 | awk -v np="$np" '
    { t[NR] = $4; steps[NR] = $9; atoms[NR] = $12 }
    END {
      bare = steps[1] * atoms[1] / t[1]; diag = steps[2] * atoms[2] / t[2];
      printf "ranks %d  atoms %d  bare %.3g particle-steps/s  with diagnostics %.3g  cost %.1f %%\n",
             np, atoms[2], bare, diag, 100 * (bare / diag - 1)
    }'
done
