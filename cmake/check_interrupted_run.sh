#!/usr/bin/env bash
# Sends SIGINT to a tool run after SECONDS and checks that it stops cleanly:
# exit code 130, a last line on stderr saying it was interrupted and wrote
# nothing (warnings about the input may come before), and none of the OUTPUTS (a ';'-separated list) written.
# Usage: check_interrupted_run.sh SECONDS OUTPUTS COMMAND [ARGS...]
set -u
seconds=$1 outputs=$2
shift 2
IFS=';' read -r -a files <<< "$outputs"
rm -f "${files[@]}"
# --foreground: without it timeout also signals its whole process group, so the
# tool gets SIGINT twice, and a second signal ends it at once by design.
err=$(timeout --foreground --preserve-status -s INT "$seconds" "$@" 2>&1 >/dev/null)
code=$?
status=0
if [ "$code" -ne 130 ]; then echo "exit code $code, expected 130 (finished before the signal?): $err"; status=1; fi
last=$(tail -n 1 <<< "$err")
if ! [[ "$last" =~ ^[a-z_]+:\ interrupted\ \(cancelled\ during\ the\ [a-z\ ]+\ phase\):\ nothing\ written$ ]]; then
  echo "unexpected last line on stderr: [$last]"; status=1
fi
for f in "${files[@]}"; do
  if [ -e "$f" ]; then echo "$f was written"; status=1; fi
done
[ $status -eq 0 ] && echo "interrupted cleanly: $last"
exit $status
