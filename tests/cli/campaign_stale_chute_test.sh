#!/usr/bin/env bash
# A campaign skips a complete chute result written with the current deck, and
# one written with a deck that differs from it in nothing that changes numbers
# (a comment and the thermo interval: other bytes, the same
# deck_physics_fingerprint); it runs again one written with a deck whose
# physics differs (a number in a fix), and, among results written before the
# physics fingerprint, one whose deck bytes differ. A re-run is made to fail
# at once (BAGNOLD_LMP=/bin/false), which shows it was started, not skipped.
# The fingerprints of an edited deck are those `bagnold chute --deck` records
# in the result of a run that fails at once.
set -euo pipefail
bagnold="$1"
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
cat > "$work/p.toml" <<'TOML'
name = "stale-test"
[chute]
geometry = "quick"
theta = [24]
kn = [2e5]
TOML
out="$work/res"
mkdir -p "$out"
id=chute_lammps_theta24_kn2e5
# A real (short) chute result with the current deck's fingerprint.
"$bagnold" chute --theta 24 --kn 2e5 --preset quick --t-equil 0.5 --t-sample 15 --out "$out/$id.h5" \
  --format json >"$work/chute.json" 2>"$work/chute.err" || { cat "$work/chute.err"; exit 1; }
"$bagnold" campaign --preset "$work/p.toml" --out "$out" --jobs 1 >"$work/same.log" 2>&1
grep -q "1 run (1 complete, skipped)" "$work/same.log" || { echo "current-deck result not skipped"; cat "$work/same.log"; exit 1; }
deck="$(/usr/bin/python3 - "$out/$id.h5" <<'PY'
import sys, h5py
with h5py.File(sys.argv[1], "r") as f:
    print(f["parameters"].attrs["deck"].decode() if isinstance(f["parameters"].attrs["deck"], bytes) else f["parameters"].attrs["deck"])
PY
)"
# The fingerprints an edited deck gives (its result from a run that fails at once).
fingerprints_of() {  # DECK NAME
  BAGNOLD_LMP=/bin/false "$bagnold" chute --theta 24 --kn 2e5 --preset quick --t-equil 0.5 --t-sample 15 \
    --deck "$1" --workdir "$work/w_$2" --out "$work/$2.h5" >/dev/null 2>&1 && { echo "the run with /bin/false succeeded"; exit 1; }
  [[ -f "$work/$2.h5" ]] || { echo "no failed result recording $1's fingerprints"; exit 1; }
}
# The result's recorded fingerprints set to another result's (or one removed, or one given).
set_fingerprints() {  # FROM.h5 | -, [KEY=VALUE | KEY=]...
  /usr/bin/python3 - "$out/$id.h5" "$@" <<'PY'
import sys, h5py
result, source, edits = sys.argv[1], sys.argv[2], sys.argv[3:]
with h5py.File(result, "r+") as f:
    p = f["parameters"].attrs
    if source != "-":
        with h5py.File(source, "r") as g:
            for key in ("deck_fingerprint", "deck_physics_fingerprint"):
                p[key] = g["parameters"].attrs[key]
    for e in edits:
        key, value = e.split("=", 1)
        if value:
            p[key] = value.encode()
        elif key in p:
            del p[key]
PY
}
campaign() {  # LOG: a campaign into $out, its status in $status
  status=0
  BAGNOLD_LMP=/bin/false "$bagnold" campaign --preset "$work/p.toml" --out "$out" --jobs 1 >"$work/$1" 2>&1 || status=$?
}
expect_skipped() {  # LOG WHAT
  grep -q "1 run (1 complete, skipped)" "$work/$1" && [[ $status -eq 0 ]] || { echo "$2: not skipped"; cat "$work/$1"; exit 1; }
}
expect_rerun() {  # LOG WHAT
  grep -q "$id: result is from another version of the chute deck: run again" "$work/$1" || { echo "$2: stale result not detected"; cat "$work/$1"; exit 1; }
  grep -q "$id: started" "$work/$1" || { echo "$2: stale run not started"; cat "$work/$1"; exit 1; }
  [[ $status -ne 0 ]] || { echo "$2: the failed re-run should make the campaign exit non-zero"; cat "$work/$1"; exit 1; }
}
keep="$work/kept.h5"
cp "$out/$id.h5" "$keep"

# A comment and another thermo interval: other bytes, the same physics.
{ echo "# an edited copy: a comment, and thermo every 250 steps in stage A"; sed 's/^thermo    1000$/thermo    250/' "$deck"; } >"$work/quiet.lmp"
cmp -s "$work/quiet.lmp" "$deck" && { echo "the quiet edit changed nothing"; exit 1; }
grep -q "^thermo    250$" "$work/quiet.lmp" || { echo "the quiet edit found no thermo line"; exit 1; }
fingerprints_of "$work/quiet.lmp" quiet
set_fingerprints "$work/quiet.h5"
campaign quiet.log
expect_skipped quiet.log "a deck edited in a comment and thermo only"

# A number in a fix: the physics differs.
sed '0,/^fix       calm all viscous 2.0$/s//fix       calm all viscous 2.5/' "$deck" >"$work/physics.lmp"
grep -q "viscous 2.5" "$work/physics.lmp" || { echo "the physics edit found no fix line"; exit 1; }
fingerprints_of "$work/physics.lmp" physics
cp "$keep" "$out/$id.h5"
set_fingerprints "$work/physics.h5"
campaign physics.log
expect_rerun physics.log "a deck edited in a fix's number"

# A result written before the physics fingerprint: current while its deck's bytes are.
cp "$keep" "$out/$id.h5"
set_fingerprints - deck_physics_fingerprint=
campaign old_same.log
expect_skipped old_same.log "an older result of the same deck bytes"
set_fingerprints - deck_physics_fingerprint= deck_fingerprint=0123456789abcdef
campaign old_other.log
expect_rerun old_other.log "an older result of other deck bytes"
echo "ok"
