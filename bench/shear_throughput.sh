#!/usr/bin/env bash
# Particle-steps per second of the homogeneous-shear deck (inputs/lammps/shear.lmp)
# with our styles (fix bagnold/shear every step, compute bagnold/coord) against
# the same deck's measurement stage with the stock pair alone (gran/hooke/history
# as bagnold/silbert sets it: xmu 1e4, k_t = 2/7 k_n, the same damping), on the
# same box and start, in one run of this script (the machine is shared: compare
# the ratio, not the rates).
#   bench/shear_throughput.sh [BAGNOLD_LMP] [tc_gd ...]    (default 2e-3 5.8e-5)
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
lmp="${1:-$here/build/plugin/lammps/bagnold-lmp}"
shift || true
tcs=("$@")
((${#tcs[@]})) || tcs=(2e-3 5.8e-5)
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
printf '%-10s %-8s %14s %14s %8s\n' tc_gd strain ours_ps/cpu-s stock_ps/cpu-s ratio
for tc in "${tcs[@]}"; do
  # k_n of this t_c gammadot: t_c = sqrt((pi^2 + ln^2 0.9) m_eff / k_n), m_eff = 1/2.
  kn=$(/usr/bin/python3 -c "import math; print(0.5*(math.pi**2+math.log(0.9)**2)/float('$tc')**2)")
  # about 2e5 steps a run whatever the stiffness (dt = t_c/20)
  strain=$(/usr/bin/python3 -c "print(round(1e4*float('$tc'), 4))")
  rate() {
    (cd "$work" && "$lmp" -in "$here/inputs/lammps/shear.lmp" -var phi 0.55 -var kn "$kn" -var strain_sample "$strain" \
      -var block_strain "$(/usr/bin/python3 -c "print(float('$strain')/16)")" -var measure "$1" -var out "$work/s.json" \
      -log "$work/log.$1" -echo none > /dev/null)
    # The last run (the measurement stage): particle-steps over its CPU time
    # (loop time x LAMMPS' "% CPU use": on a shared machine the wall time also
    # counts the time the process waited for a core).
    awk '/^Loop time of/ {t=$4; s=$9; n=$12} /% CPU use/ {c=$1+0} END {printf "%.4g\n", s*n/(t*c/100)}' "$work/log.$1"
  }
  # interleaved twice, the better of each: load that comes and goes hits both alike
  o1=$(rate yes); s1=$(rate no); o2=$(rate yes); s2=$(rate no)
  ours=$(/usr/bin/python3 -c "print(max($o1, $o2))")
  stock=$(/usr/bin/python3 -c "print(max($s1, $s2))")
  printf '%-10s %-8s %14s %14s %8.3f\n' "$tc" "$strain" "$ours" "$stock" "$(/usr/bin/python3 -c "print($ours/$stock)")"
done
