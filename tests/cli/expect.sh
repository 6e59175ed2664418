#!/usr/bin/env bash
# expect.sh RC REGEX CMD...: run CMD, require exit status RC and combined
# stdout+stderr matching the extended regex REGEX. Used by the CLI tests.
set -u
want_rc="$1"; regex="$2"; shift 2
out="$("$@" 2>&1)"; rc=$?
if [[ "$rc" != "$want_rc" ]]; then
  printf 'exit status %s, expected %s\n--- output ---\n%s\n' "$rc" "$want_rc" "$out"; exit 1
fi
if ! grep -Eq -- "$regex" <<<"$out"; then
  printf 'output does not match /%s/\n--- output ---\n%s\n' "$regex" "$out"; exit 1
fi
exit 0
