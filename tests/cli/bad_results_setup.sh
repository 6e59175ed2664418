#!/usr/bin/env bash
# bad_results_setup.sh BAGNOLD MAKE_BAD_RESULTS DIR: a tiny good ED result and
# checkpoint, then the damaged and foreign variants the CLI corpus hands to
# `bagnold report` and `bagnold ed --resume` (DIR/<case>/run.h5, DIR/ckpt/*).
set -eu
bagnold="$1"; make_bad="$2"; dir="$3"
rm -rf "$dir"; mkdir -p "$dir/good" "$dir/ckpt"
"$bagnold" ed --phi 0.5 --n 500 --equilibrate 10 --average 20 --blocks 4 --no-rdf \
  --out "$dir/good/run.h5" --checkpoint "$dir/ckpt/good.ckpt" --checkpoint-every 10 >/dev/null
"$make_bad" "$dir/good/run.h5" "$dir"
ck="$dir/ckpt/good.ckpt"
size=$(stat -c %s "$ck")
head -c $((size / 2)) "$ck" >"$dir/ckpt/truncated.ckpt"
head -c 16 "$ck" >"$dir/ckpt/header_only.ckpt"
: >"$dir/ckpt/empty.ckpt"
# One byte flipped in the middle: the checksum must catch it.
cp "$ck" "$dir/ckpt/flipped.ckpt"
printf '\xff' | dd of="$dir/ckpt/flipped.ckpt" bs=1 seek=$((size / 2)) conv=notrunc status=none
cp "$dir/text/run.h5" "$dir/ckpt/text.ckpt"
cp "$dir/good/run.h5" "$dir/ckpt/result.h5"
# A checkpoint whose schedule sidecar is not JSON.
cp "$ck" "$dir/ckpt/bad_sidecar.ckpt"
echo 'not json {' >"$dir/ckpt/bad_sidecar.ckpt.json"
