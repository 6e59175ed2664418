#!/bin/sh
# Energy drift of a closed elastic system vs time step (docs/accuracy.md,
# "DE: time step"): scripts/accuracy/elastic_box.lmp at dt = t_c/F for each F;
# prints the relative change of the mean kinetic energy from 2-4 tau (after
# the lattice has melted) to the last 2 tau of a 20 tau run.
#   scripts/accuracy/de_energy_drift.sh path/to/bagnold-lmp [F ...]   (default 10 20 50 100)
set -eu
here=$(cd "$(dirname "$0")/../.." && pwd)
lmp=$(realpath "$1"); shift
fractions=${*:-10 20 50 100}
work=${DE_WORK:-$(mktemp -d)}
echo "| t_c/dt | steps | mean KE, 2-4 tau | mean KE, 18-20 tau | relative change | wall s |"
echo "|---|---|---|---|---|---|"
for f in $fractions; do
  d="$work/elastic$f"; mkdir -p "$d"
  (cd "$d" && "$lmp" -in "$here/scripts/accuracy/elastic_box.lmp" -log none -echo none -var dt_fraction "$f" > out.txt 2>&1) ||
    { echo "F = $f failed: $d/out.txt"; exit 1; }
  awk -v f="$f" 'BEGIN { n = 0 }
    $1 == "Step" { h = 1; next }
    h && /^Loop time/ { wall = $4; steps = $9; h = 0; next }
    h && NF == 3 && $1 ~ /^[0-9]+$/ { t[n] = $2; k[n] = $3; n++ }
    END {
      end = t[n - 1]
      for (i = 0; i < n; i++) {
        if (t[i] >= 2 && t[i] <= 4) { a += k[i]; na++ }
        if (t[i] >= end - 2) { b += k[i]; nb++ }
      }
      a /= na; b /= nb
      printf "| %s | %d | %.6g | %.6g | %+.2e | %.1f |\n", f, steps, a, b, (b - a) / a, wall
    }' "$d/out.txt"
done
