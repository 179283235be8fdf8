#!/usr/bin/env bash
# One hostile case: run a tool on bad input and check that it fails the way the brief asks.
#   run_case.sh <bin> <fixtures> <shared-data> <exit> <message-regex> <command...>
# <exit> is a number or "nonzero". The command runs through bash in a fresh copy of <fixtures>,
# with $BIN (the tools) and $DATA (../shared/data) set. The case passes when
#   - the exit code is as expected (never a signal: 128+n fails),
#   - the last line of stderr matches <message-regex> (extended regex, grep -E),
#   - stderr shows no crash or library noise (terminate, HDF5-DIAG, libpng, sanitizer, Segmentation),
#   - and the folder is exactly as before: no input changed, no output or temporary file left.
# A command "SETUP :: TEST" runs SETUP first (making the bad input, e.g. with printf or make_bad_file)
# and takes the snapshot after it, so the made files are inputs too and must not change.
# A command containing $DATA exits 77 (skipped) when the shared data is absent.
set -uo pipefail
bin=$(cd "$1" && pwd) fixtures=$2 data=$3 expect=$4 regex=$5
shift 5
command="$*"
if [[ "$command" == *'$DATA'* && ! -d "$data" ]]; then echo "skipped: no $data"; exit 77; fi
[ -d "$fixtures" ] || { echo "FAIL: fixtures $fixtures missing (hostile.fixtures did not run)"; exit 1; }
work=$(mktemp -d)
trap 'chmod -R u+w "$work" 2>/dev/null; rm -rf "$work"' EXIT
cp -a "$fixtures/." "$work/"
cd "$work"
snapshot() { find . -path ./.stderr -prune -o -type f -print0 | sort -z | xargs -0 -r sha256sum; find . -mindepth 1 -not -type f | sort; }
setup=""
if [[ "$command" == *' :: '* ]]; then setup=${command%% :: *} command=${command#* :: }; fi
if [ -n "$setup" ] && ! BIN=$bin DATA=$data bash -c "$setup" >/dev/null; then echo "FAIL: setup failed: $setup"; exit 1; fi
before=$(snapshot)
BIN=$bin DATA=$data timeout 120 bash -c "$command" >/dev/null 2>.stderr
code=$?
mv .stderr ../.stderr.$$ && stderr_file=../.stderr.$$
trap 'chmod -R u+w "$work" 2>/dev/null; rm -rf "$work" "$stderr_file"' EXIT
after=$(snapshot)
fail=0
[ -n "$setup" ] && echo "setup: $setup"
echo "command: $command"
echo "exit: $code"; echo "stderr:"; sed 's/^/  | /' "$stderr_file"
if [ "$code" -eq 124 ]; then echo "FAIL: hung (killed after 120 s)"; fail=1;
elif [ "$code" -gt 128 ]; then echo "FAIL: killed by signal $((code - 128))"; fail=1;
elif [ "$expect" = nonzero ]; then [ "$code" -ne 0 ] || { echo "FAIL: succeeded, expected a failure"; fail=1; };
elif [ "$code" -ne "$expect" ]; then echo "FAIL: exit $code, expected $expect"; fail=1; fi
last=$(grep -v '^[[:space:]]*$' "$stderr_file" | tail -n 1)
if ! grep -Eq -- "$regex" <<<"$last"; then echo "FAIL: last stderr line does not match /$regex/"; fail=1; fi
if grep -Eq 'terminate called|HDF5-DIAG|libpng|AddressSanitizer|runtime error:|Segmentation|Aborted|core dumped' "$stderr_file"; then
  echo "FAIL: crash or library noise on stderr"; fail=1
fi
if [ "$before" != "$after" ]; then
  echo "FAIL: the folder changed:"; diff <(echo "$before") <(echo "$after") | sed 's/^/  /'; fail=1
fi
[ "$fail" -eq 0 ] && echo "ok"
exit "$fail"
