#!/usr/bin/env bash
# Disk full (issue 14): each writing tool runs with its output on a 64 kB tmpfs and must fail with
# one clean line that names the output and says the device is full, exit non-zero, and leave
# nothing on the tmpfs (no output, no temporary file).
#   disk_full.sh <bin> <fixtures> <shared-data>
# Needs root and a working mount; otherwise it skips (exit 77) and says why. The CVAR relabel run
# needs the shared data and is skipped alone without it.
set -uo pipefail
bin=$(cd "$1" && pwd) fixtures=$2 data=$3
if [ "$(id -u)" -ne 0 ]; then echo "skipped: the disk-full test mounts a tmpfs and needs root"; exit 77; fi
[ -d "$fixtures" ] || { echo "FAIL: fixtures $fixtures missing (hostile.fixtures did not run)"; exit 1; }
full=$(mktemp -d)
if ! mount -t tmpfs -o size=64k tmpfs "$full" 2>/dev/null; then rmdir "$full"; echo "skipped: cannot mount a tmpfs here"; exit 77; fi
trap 'umount "$full"; rmdir "$full"' EXIT
fail=0
one() {  # one <name> <command...>: the command writes onto $full
  local name=$1
  shift
  local err
  err=$("$@" 2>&1 >/dev/null)
  local code=$?
  local last
  last=$(grep -v '^[[:space:]]*$' <<<"$err" | tail -n 1)
  local lines
  lines=$(grep -vc '^[[:space:]]*$' <<<"$err")
  echo "$name: exit $code: $last"
  if [ "$code" -eq 0 ] || [ "$code" -gt 128 ]; then echo "  FAIL: expected a clean failure"; fail=1; fi
  if [ "$lines" -ne 1 ]; then echo "  FAIL: $lines lines on stderr, expected one:"; sed 's/^/  | /' <<<"$err"; fail=1; fi
  if ! grep -qi 'no space left on device' <<<"$last" || ! grep -q "$full" <<<"$last"; then
    echo "  FAIL: the message must name the output on $full and say 'no space left on device'"; fail=1
  fi
  if [ -n "$(ls -A "$full")" ]; then echo "  FAIL: left on the tmpfs: $(ls -A "$full")"; fail=1; rm -rf "${full:?}"/*; fi
}
one synth "$bin/hf-label" synth --camera icvl --frames 16 --seed 1 --out "$full/synth.h5"
one convert "$bin/hf-data" convert --dataset pack --root "$fixtures/pack.h5" --cycle-to 64 --out "$full/convert.h5"
one train "$bin/hf-train" rdf --data "$fixtures/pack.h5" --trees 8 --max-depth 12 --seed 1 --out "$full/model.h5"
if [ -d "$data/cvar" ]; then
  one relabel "$bin/hf-label" relabel --dataset cvar --root "$data/cvar" --sequences P1 --max-frames 64 --out "$full/relabel.h5"
else
  echo "relabel: skipped (no $data/cvar)"
fi
[ "$fail" -eq 0 ] && echo "ok"
exit "$fail"
