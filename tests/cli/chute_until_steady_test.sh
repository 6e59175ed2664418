#!/usr/bin/env bash
# bagnold chute --until-steady: the run extended window by window, each
# window landing in <out>.windows/ with its state, and a re-run resuming.
#   A. ED chute (quick geometry, 12 tau windows): the run stops at its first
#      steady window or before a window that would pass the budget; --out is
#      the deciding window's file byte for byte; every earlier window is
#      transient (or accelerating); each window after the first continues
#      the one before (its flow_before_tau is the sum of those before).
#   B. The same command again runs nothing ("landed before" for each window)
#      and prints the same summary; with --steady-windows 2 it keeps the
#      landed windows and runs on after the first steady one.
#   C. Killed while a later window runs: the windows that landed stay, the
#      re-run starts after them, and every window's summary equals the
#      uninterrupted run's (a window continues the state file, killed or not).
#   D. The same --out with another angle is refused: the folder holds
#      another run's windows; a record missing a key this run leaves unused
#      is this run, one missing a used key or holding a malformed value is not.
#   E. DE (LAMMPS, quick, 12 tau windows, 30 deg: accelerating): window 1
#      continues window 0's restart at the same k_n (a stage of
#      chute_continue.lmp) without equilibration, and the budget stops a third;
#      --u-surface and --seed build window 0's packing only. Its decks moved to
#      another folder, or given a comment, are the same decks; a deck edited in
#      place that changes the physics is another run.
set -euo pipefail
bagnold="$1"
part="${2:-ed}"  # ed: A-D (the ED chute); lammps: E (a LAMMPS chute, not under the sanitizers)
work="$(mktemp -d)"
cleanup() {
  [[ -n "${pid:-}" ]] && kill -9 "$pid" 2>/dev/null || true
  rm -rf "$work"
}
trap cleanup EXIT
py=/usr/bin/python3
# ED quick chute from a fast start: a few windows of 12 tau (4 blocks of 3).
ed=(chute --engine ed --theta 24 --kn 2e10 --preset quick --u-surface 6 --t-equil 2 --t-sample 12 --format json)

summary() {  # the JSON summary without its timing keys
  "$py" -c 'import json,sys; d=json.load(open(sys.argv[1])); [d.pop(k,None) for k in ("wall_seconds","out","until_steady")]; print(json.dumps(d,sort_keys=True))' "$1"
}
window_summary() {  # a window file's /summary and status, without timing
  "$py" - "$1" <<'EOF'
import h5py, json, sys
with h5py.File(sys.argv[1], "r") as f:
    s = {k: (v.decode() if isinstance(v, bytes) else (str(v) if hasattr(v, "dtype") and v.dtype.kind in "SO" else float(v)))
         for k, v in f["summary"].attrs.items() if k != "wall_seconds"}
    s["status"] = f.attrs["status"].decode() if isinstance(f.attrs["status"], bytes) else str(f.attrs["status"])
print(json.dumps(s, sort_keys=True))
EOF
}
drop_key() {  # remove one key from a JSON record
  "$py" -c 'import json,sys; d=json.load(open(sys.argv[1])); del d[sys.argv[2]]; json.dump(d, open(sys.argv[1], "w"))' "$1" "$2"
}
expect_refused() {  # WHAT NEEDLE CMD...: CMD exits 2 with NEEDLE in its output
  local what="$1" needle="$2" out rc
  shift 2
  set +e
  out="$("$@" 2>&1)"
  rc=$?
  set -e
  [[ $rc -eq 2 && "$out" == *"$needle"* ]] || { echo "$what (exit $rc): $out"; exit 1; }
}
param() {  # a result file's parameter
  "$py" -c 'import h5py,sys; v=h5py.File(sys.argv[1],"r")["parameters"].attrs[sys.argv[2]]; print(v.decode() if isinstance(v,bytes) else v)' "$1" "$2"
}

if [[ "$part" == ed ]]; then
# ----- A -----
"$bagnold" "${ed[@]}" --until-steady 60 --out "$work/a.h5" >"$work/a.json" 2>"$work/a.err"
read -r windows last steady flow budget < <("$py" -c '
import json,sys; u=json.load(open(sys.argv[1]))["until_steady"]
print(u["windows"], u["window"], int(u["steady"]), u["flow_tau"], u["budget_tau"])' "$work/a.json")
[[ $last -eq $((windows - 1)) ]] || { echo "A: the deciding window $last is not the last of $windows"; exit 1; }
cmp "$work/a.h5" "$work/a.windows/w$last.h5" || { echo "A: --out is not the deciding window's file"; exit 1; }
status="$("$py" -c 'import json,sys; print(json.load(open(sys.argv[1]))["status"])' "$work/a.json")"
if [[ $steady -eq 1 ]]; then
  [[ $status == steady ]] || { echo "A: until_steady.steady but status $status"; exit 1; }
else
  [[ $status != steady ]] || { echo "A: status steady but until_steady.steady false"; exit 1; }
  # not steady: the next 12 tau window would pass the budget
  "$py" -c 'import sys; f,b=map(float,sys.argv[1:]); sys.exit(0 if f+12>b else 1)' "$flow" "$budget" ||
    { echo "A: stopped at $flow of $budget tau though another window fits"; exit 1; }
fi
sum=0
for k in $(seq 0 $last); do
  f="$work/a.windows/w$k.h5"
  [[ -f "$f" && -f "$work/a.windows/w$k.ckpt" ]] || { echo "A: window $k has no file or state"; exit 1; }
  [[ "$(param "$f" window)" == "$k" ]] || { echo "A: w$k.h5 records window $(param "$f" window)"; exit 1; }
  before="$(param "$f" flow_before_tau)"
  "$py" -c 'import sys; sys.exit(0 if abs(float(sys.argv[1])-float(sys.argv[2]))<1e-9 else 1)' "$before" "$sum" ||
    { echo "A: window $k starts at $before tau, the windows before it sum to $sum"; exit 1; }
  sum="$("$py" -c 'import sys; print(float(sys.argv[1]) + (14 if int(sys.argv[2])==0 else 12))' "$sum" "$k")"
  if [[ $k -lt $last ]]; then
    s="$(window_summary "$f" | "$py" -c 'import json,sys; print(json.load(sys.stdin)["status"])')"
    [[ $s == transient || $s == accelerating || $s == no-steady-state ]] ||
      { echo "A: window $k ($s) did not end the run but is not transient"; exit 1; }
  fi
done
[[ $windows -ge 2 ]] || echo "A: note: steady in the first window; C and the continuation are tested by E only"
grep -q "window 0 " "$work/a.err" || { echo "A: no progress line per window"; cat "$work/a.err"; exit 1; }

# ----- B -----
# A study prunes the states of all but the last window: a window with a later result is still landed.
[[ $windows -ge 2 ]] && rm "$work/a.windows/w0.ckpt"
"$bagnold" "${ed[@]}" --until-steady 60 --out "$work/a.h5" >"$work/b.json" 2>"$work/b.err"
[[ "$(grep -c 'landed before' "$work/b.err")" -eq $windows ]] || { echo "B: the re-run ran a window again"; cat "$work/b.err"; exit 1; }
[[ "$(summary "$work/a.json")" == "$(summary "$work/b.json")" ]] || { echo "B: the re-run's summary differs"; exit 1; }

# ----- B2: asking for 2 steady windows in a row continues the same folder -----
if [[ $steady -eq 1 ]]; then
  cp -r "$work/a.windows" "$work/b2.windows"
  "$bagnold" "${ed[@]}" --until-steady 60 --steady-windows 2 --out "$work/b2.h5" >"$work/b2.json" 2>"$work/b2.err"
  [[ "$(grep -c 'landed before' "$work/b2.err")" -eq $windows ]] || { echo "B2: the landed windows were not kept"; cat "$work/b2.err"; exit 1; }
  read -r n2 row2 st2 < <("$py" -c '
import json,sys; d=json.load(open(sys.argv[1])); u=d["until_steady"]; print(u["windows"], u["steady_in_a_row"], int(u["steady"]))' "$work/b2.json")
  [[ $n2 -gt $windows ]] || { echo "B2: no window after the first steady one"; exit 1; }
  if [[ $st2 -eq 1 ]]; then [[ $row2 -ge 2 ]] || { echo "B2: steady with $row2 in a row"; exit 1; }; fi
fi

# ----- C -----
if [[ $windows -ge 2 ]]; then
  "$bagnold" "${ed[@]}" --until-steady 60 --out "$work/c.h5" >/dev/null 2>"$work/c.err" &
  pid=$!
  for _ in $(seq 1 1200); do [[ -f "$work/c.windows/w0.h5" ]] && break; sleep 0.1; done
  [[ -f "$work/c.windows/w0.h5" ]] || { echo "C: window 0 never landed"; exit 1; }
  kill -9 "$pid"; wait "$pid" 2>/dev/null || true; pid=""
  [[ ! -f "$work/c.h5" ]] || { echo "C: a killed run left --out"; exit 1; }
  "$bagnold" "${ed[@]}" --until-steady 60 --out "$work/c.h5" >"$work/c.json" 2>"$work/c2.err"
  grep -q "window 0 .*landed before" "$work/c2.err" || { echo "C: the re-run ran window 0 again"; cat "$work/c2.err"; exit 1; }
  for k in $(seq 0 $last); do
    [[ "$(window_summary "$work/a.windows/w$k.h5")" == "$(window_summary "$work/c.windows/w$k.h5")" ]] ||
      { echo "C: window $k differs after the kill and resume"; exit 1; }
  done
fi

# ----- D -----
expect_refused "D: another run's folder not refused" "holds the windows of another run (theta 23" \
  "$bagnold" chute --engine ed --theta 23 --kn 2e10 --preset quick --u-surface 6 --t-equil 2 --t-sample 12 \
  --until-steady 60 --out "$work/a.h5"
# A record written before a key existed (here ed_state_in, unused by this run)
# is the same run: the command continues it and the record gains the key.
drop_key "$work/a.windows/run.json" ed_state_in
"$bagnold" "${ed[@]}" --until-steady 60 --out "$work/a.h5" >"$work/d.json" 2>"$work/d.err" ||
  { echo "D: a record without ed_state_in was refused:"; cat "$work/d.err"; exit 1; }
"$py" -c 'import json,sys; sys.exit(0 if json.load(open(sys.argv[1]))["ed_state_in"] == "" else 1)' "$work/a.windows/run.json" ||
  { echo "D: the record did not gain ed_state_in"; exit 1; }
# A key the run uses, absent from the record, is another run.
drop_key "$work/a.windows/run.json" theta
expect_refused "D: a record without theta was taken for this run" "theta 24.0 (was absent)" \
  "$bagnold" "${ed[@]}" --until-steady 60 --out "$work/a.h5"
# A record whose deck is no string is refused by name, not by a crash.
"$py" -c 'import json,sys; d=json.load(open(sys.argv[1])); d["deck"] = 5; json.dump(d, open(sys.argv[1], "w"))' \
  "$work/a.windows/run.json"
expect_refused "D: a record with a numeric deck was not refused by name" "records deck as 5, not a string" \
  "$bagnold" "${ed[@]}" --until-steady 60 --out "$work/a.h5"

fi

# ----- E -----
# 30 deg accelerates (well beyond the flowing range): never steady, so the
# budget of 33.7 tau holds window 0 (5.2 + 0.5 + 12) and window 1 (2 + 12), not a third.
if [[ "$part" == lammps ]]; then
  inputs="$(cd "$(dirname "$0")/../../inputs/lammps" && pwd)"
  mkdir "$work/decks"
  cp "$inputs/chute.lmp" "$inputs/chute_continue.lmp" "$work/decks/"
  de=(chute --theta 30 --kn 2e5 --preset quick --t-equil 0.5 --t-sample 12 --dt-fraction 20 --format json)
  "$bagnold" "${de[@]}" --u-surface 3 --seed 7 --deck "$work/decks/chute.lmp" --until-steady 33.7 --out "$work/e.h5" \
    >"$work/e.json" 2>"$work/e.err" || { cat "$work/e.err"; exit 1; }
  read -r n st < <("$py" -c 'import json,sys; d=json.load(open(sys.argv[1])); print(d["until_steady"]["windows"], d["status"])' "$work/e.json")
  [[ $n -eq 2 && $st != steady ]] || { echo "E: a 30 deg chute gave $n windows, status $st (expected 2, not steady)"; exit 1; }
  [[ "$(param "$work/e.windows/w1.h5" restart_in)" == "$work/e.windows/w0.restart" ]] ||
    { echo "E: window 1 does not continue window 0's restart"; exit 1; }
  [[ "$(param "$work/e.windows/w1.h5" kn_from)" == "200000.0" ]] || { echo "E: window 1 ramps from another k_n"; exit 1; }
  [[ "$(param "$work/e.windows/w1.h5" t_equil)" == "0.0" ]] || { echo "E: window 1 equilibrates again"; exit 1; }
  [[ "$(param "$work/e.windows/w1.h5" deck)" == "$work/decks/chute_continue.lmp" ]] ||
    { echo "E: window 1 does not continue with the chute_continue.lmp beside --deck"; exit 1; }
  cmp "$work/e.h5" "$work/e.windows/w1.h5" || { echo "E: --out is not window 1's file"; exit 1; }
  # The decks in another folder, one with a comment more: the same run, nothing runs again.
  mv "$work/decks" "$work/decks2"
  echo "# a comment changes no number" >>"$work/decks2/chute.lmp"
  before="$(stat -c %Y "$work/e.windows/w1.h5")"
  "$bagnold" "${de[@]}" --u-surface 3 --seed 7 --deck "$work/decks2/chute.lmp" --until-steady 33.7 --out "$work/e.h5" \
    >"$work/e2.json" 2>"$work/e2.err" || { echo "E: the moved decks were refused:"; cat "$work/e2.err"; exit 1; }
  [[ "$(stat -c %Y "$work/e.windows/w1.h5")" == "$before" ]] || { echo "E: the moved decks ran a window again"; exit 1; }
  grep -q "decks2/chute.lmp" "$work/e.windows/run.json" || { echo "E: the record does not name the moved deck"; exit 1; }
  # The same path, another physics (the Coulomb cap the deck defaults to): another run.
  sed -i 's/^variable  xmu         index 1e4/variable  xmu         index 0.5/' "$work/decks2/chute.lmp"
  grep -q "index 0.5" "$work/decks2/chute.lmp" || { echo "E: the deck edit did not apply"; exit 1; }
  expect_refused "E: a deck edited in place was taken for the same run" \
    "holds the windows of another run (deck $work/decks2/chute.lmp of physics" \
    "$bagnold" "${de[@]}" --u-surface 3 --seed 7 --deck "$work/decks2/chute.lmp" --until-steady 33.7 --out "$work/e.h5"
fi
if [[ "$part" == ed ]]; then
  echo "until-steady: ED $windows windows (steady=$steady, flow $flow of $budget tau), resumed and refused as it should"
else
  echo "until-steady: a LAMMPS chute's windows continue its restart"
fi
