# Shared by the CLI test scripts (source "$(dirname "$0")/lib.sh"): the small
# presets they run and the waiting on a background run.

# name_toml NAME: a preset's first line.
name_toml() { printf 'name = "%s"\n' "$1"; }

# ed_toml AVERAGE [SEED]: the two-run ED sweep of the tests (phi 0.30, 0.35 at
# N = 256, 200 collisions per particle of equilibration).
ed_toml() {
  printf '[ed]\nphi = [0.30, 0.35]\nn = [256]\nequilibrate = 200\naverage = %s\nseed = %s\n' "$1" "${2:-3}"
}

# ladder_toml KNS [LINE...]: a quick-geometry ladder at 24 deg over the
# stiffnesses KNS ("2e5, 2e6"), each further argument one more line of it.
ladder_toml() {
  printf '[chute]\ngeometry = "quick"\n[[chute.ladder]]\ntheta = [24]\nkn = [%s]\n' "$1"
  shift
  for line in "$@"; do printf '%s\n' "$line"; done
}

# wait_for FILE PID: until FILE exists or PID has ended, up to 300 s; fails
# when FILE is not there.
wait_for() {
  for _ in $(seq 1 3000); do
    [[ -e "$1" ]] && return 0
    kill -0 "$2" 2>/dev/null || break
    sleep 0.1
  done
  [[ -e "$1" ]]
}

# kill_group PID: SIGKILL to the process group PID leads (started by setsid), reaped.
kill_group() {
  kill -9 -- -"$1" 2>/dev/null || true
  wait "$1" 2>/dev/null || true
}
