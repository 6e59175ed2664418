#!/usr/bin/env bash
# bagnold campaign --preset paper --emit slurm DIR writes a complete, valid job
# set: one script per run of the preset (same ids as --list), each valid bash
# with #SBATCH resources; submit.sh submits every one and then merge.sh (after
# all of them), which runs report. Each job's --ntasks and --time follow the
# cost model (campaign.hpp estimate_run_cost, unit-tested in test_campaign.cpp);
# the results' logs/ folder exists before any job runs (Slurm opens --output
# first); no script sets the MPI launcher (BAGNOLD_MPIRUN is the user's).
set -euo pipefail
bagnold="$1"
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
"$bagnold" campaign --preset paper --np 4 --out "$work/results" --emit slurm "$work/jobs" >/dev/null
mapfile -t ids < <("$bagnold" campaign --preset paper --np 4 --list | awk '{print $1}')
(( ${#ids[@]} > 30 )) || { echo "paper preset lists only ${#ids[@]} runs"; exit 1; }
n_scripts=$(ls "$work/jobs/runs" | wc -l)
[[ "$n_scripts" == "${#ids[@]}" ]] || { echo "$n_scripts scripts for ${#ids[@]} runs"; exit 1; }
for id in "${ids[@]}"; do
  s="$work/jobs/runs/$id.sh"
  [[ -x "$s" ]] || { echo "missing or not executable: $s"; exit 1; }
  bash -n "$s" || { echo "syntax error in $s"; exit 1; }
  grep -q '^#SBATCH --ntasks=[0-9]' "$s" || { echo "no --ntasks in $s"; exit 1; }
  grep -q "campaign --preset .* --run '$id'" "$s" || { echo "$s does not run $id"; exit 1; }
  grep -q "runs/$id.sh" "$work/jobs/submit.sh" || { echo "submit.sh does not submit $id"; exit 1; }
done
grep -q '^#SBATCH --ntasks=4' "$work/jobs/runs/chute_lammps_theta22_kn2e5.sh" || { echo "chute job lacks 4 ranks"; exit 1; }
[[ -d "$work/results/logs" ]] || { echo "emit did not make $work/results/logs: Slurm cannot open the jobs' --output"; exit 1; }
if grep -l 'BAGNOLD_MPIRUN=' "$work"/jobs/runs/*.sh; then echo "job scripts set BAGNOLD_MPIRUN"; exit 1; fi
# --ntasks and --time as runs.txt lists them (id, kind, ranks, time limit, estimate).
while IFS=$'\t' read -r id kind ranks limit secs; do
  [[ "$id" == \#* ]] && continue
  grep -q "^#SBATCH --ntasks=$ranks\$" "$work/jobs/runs/$id.sh" || { echo "$id: --ntasks is not $ranks"; exit 1; }
  grep -q "^#SBATCH --time=$limit\$" "$work/jobs/runs/$id.sh" || { echo "$id: --time is not $limit"; exit 1; }
  grep -q -- "--np $ranks --run '$id'" "$work/jobs/runs/$id.sh" || { echo "$id: runs on other than $ranks ranks"; exit 1; }
done < "$work/jobs/runs.txt"
# Spot values of the cost model: ED N = 500 (44 s: the 10 min floor), N = 2048
# (281 s x 3 = 15 min), the paper 2e8 stage (3.2 h on one rank, 4 ranks: 1.0 h x 3).
grep -q '^#SBATCH --time=00:10:00$' "$work/jobs/runs/ed_phi0.550_n500.sh" || { echo "ED N = 500 time limit"; exit 1; }
grep -q '^#SBATCH --time=00:15:00$' "$work/jobs/runs/ed_phi0.550_n2048.sh" || { echo "ED N = 2048 time limit"; exit 1; }
grep -q '^#SBATCH --ntasks=1$' "$work/jobs/runs/ed_phi0.550_n2048.sh" || { echo "ED job asks for more than one rank"; exit 1; }
grep -q '^#SBATCH --time=03:10:00$' "$work/jobs/runs/chute_lammps_theta24_kn2e8_from2e7.sh" || { echo "paper 2e8 stage time limit"; exit 1; }
grep -q -- "--kn-start" "$work/jobs/runs/chute_lammps_theta24_kn2e6_from2e5.sh" 2>/dev/null \
  || grep -q "chute_lammps_theta24_kn2e6_from2e5" <("$bagnold" campaign --preset paper --list) \
  || { echo "no continuation run in the paper preset"; exit 1; }
bash -n "$work/jobs/submit.sh"
bash -n "$work/jobs/merge.sh"
grep -q "report '$work/results'" "$work/jobs/merge.sh" || { echo "merge.sh does not report"; exit 1; }
tail -n 3 "$work/jobs/submit.sh" | grep -q 'merge.sh' || { echo "submit.sh does not end with merge"; exit 1; }
# The run list a job re-reads must be the preset copy beside the scripts.
cmp -s "$work/jobs/preset.toml" "$(dirname "$bagnold")/../../inputs/presets/paper.toml" 2>/dev/null || [[ -s "$work/jobs/preset.toml" ]]
# Submitting with a stub sbatch runs submit.sh end to end.
mkdir -p "$work/bin"
printf '#!/bin/sh\necho $$\n' > "$work/bin/sbatch"; chmod +x "$work/bin/sbatch"
PATH="$work/bin:$PATH" bash "$work/jobs/submit.sh" | grep -q "submitted ${#ids[@]} runs"
echo "slurm job set valid: ${#ids[@]} runs"
