#!/bin/sh
# Throughput of the paper-size chute (inputs/lammps/chute.lmp) with and without
# our diagnostics at their default sampling, in one run per rank count: the
# deck's equilibration segment runs bare LAMMPS, the measurement segment adds
# compute bagnold/coord, compute bagnold/forceratio and fix bagnold/slab
# (sampling every 0.01 tau); an equal bare segment (t_bare) runs just before
# it from the same, equilibrated state. Prints particle-steps/s of both and the cost.
#
#   bench/chute_throughput.sh [path/to/bagnold-lmp] [ranks...]    (default ranks: 1 2)
set -eu
here=$(cd "$(dirname "$0")/.." && pwd)
lmp=$(realpath "${1:-$here/build/plugin/lammps/bagnold-lmp}")
[ $# -gt 0 ] && shift
ranks=${*:-1 2}
tau=${BENCH_TAU:-3}
equil=${BENCH_EQUIL:-20}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
root=""
[ "$(id -u)" = 0 ] && root="--allow-run-as-root"
for np in $ranks; do
  if [ "$np" = 1 ]; then run="$lmp"; else run="mpirun $root --oversubscribe -np $np $lmp"; fi
  (cd "$work" && $run -in "$here/inputs/lammps/chute.lmp" -log none -echo none \
      -var t_equil "$equil" -var t_bare "$tau" -var t_sample "$tau" -var theta 24 -var kn 2e5 > "out$np.txt" 2>&1) ||
    { echo "bagnold-lmp failed on $np ranks, see $work/out$np.txt"; tail -5 "$work/out$np.txt"; exit 1; }
  # The last two runs: the bare segment, the measurement (diagnostics). The
  # diagnostics run in end_of_step, i.e. in LAMMPS' "Modify" timer: its
  # growth is their cost, less sensitive to other load on the machine than
  # the ratio of total throughputs (printed too).
  awk -v np="$np" '
    /^Loop time/ { n++; t[n] = $4; steps[n] = $9; atoms[n] = $12 }
    /^Modify / { modify[n] = $5 }
    END {
      a = n - 1; b = n;
      bare = steps[a] * atoms[a] / t[a]; diag = steps[b] * atoms[b] / t[b];
      printf "ranks %d  atoms %d  bare %.3g particle-steps/s  with diagnostics %.3g  (throughput ratio %.3f)  Modify %.3g s -> %.3g s: cost %.1f %% of the bare run\n",
             np, atoms[b], bare, diag, diag / bare, modify[a], modify[b], 100 * (modify[b] - modify[a]) / t[a]
    }' "$work/out$np.txt"
done
