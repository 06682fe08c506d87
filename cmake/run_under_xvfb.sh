#!/usr/bin/env bash
# Runs a command under an Xvfb server of its own (the demo's tests), as
# `xvfb-run -a` does, but stops the server and waits for it before removing
# its files: xvfb-run removes its temporary directory before it stops the
# server, and now and then fails there with exit code 5 ("problem while
# cleaning up temporary directory"), which failed a passing test in CI.
# The server picks a free display itself (-displayfd): runs may overlap.
# Usage: run_under_xvfb.sh COMMAND [ARGUMENTS...]; exits with COMMAND's code.
set -u
dir=$(mktemp -d -t run_under_xvfb.XXXXXX)
Xvfb -displayfd 3 -screen 0 1280x1024x24 -nolisten tcp 3>"$dir/display" >"$dir/log" 2>&1 &
server=$!
for _ in $(seq 200); do
  [ -s "$dir/display" ] && break
  kill -0 "$server" 2>/dev/null || break
  sleep 0.05
done
display=$(cat "$dir/display" 2>/dev/null)
if [ -z "$display" ]; then
  echo "run_under_xvfb: Xvfb did not start: $(tr '\n' ' ' <"$dir/log")" >&2
  kill "$server" 2>/dev/null
  rm -rf "$dir"
  exit 1
fi
DISPLAY=":$display" "$@"
status=$?
kill "$server" 2>/dev/null
wait "$server" 2>/dev/null
rm -rf "$dir"
exit "$status"
