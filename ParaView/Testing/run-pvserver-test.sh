#!/bin/sh
# run-pvserver-test.sh MPIRUN PVSERVER PVPYTHON RANKS SCRIPT ARGS...
# Starts RANKS pvserver ranks under mpirun on a free local port, runs the pvpython SCRIPT
# connected to it (SCRIPT ARGS --server PORT), and always stops the server at the end.
# Every wait is bounded: the server must listen within 60 s, the client end within 240 s.
set -eu
mpirun=$1 pvserver=$2 pvpython=$3 ranks=$4
shift 4
port=$(python3 -c 'import socket; s = socket.socket(); s.bind(("127.0.0.1", 0)); print(s.getsockname()[1])')
log=$(mktemp)
"$mpirun" --allow-run-as-root --oversubscribe -np "$ranks" -x DISPLAY -x PYTHONPATH \
  "$pvserver" --server-port="$port" --force-offscreen-rendering >"$log" 2>&1 &
server=$!
stop() {
  kill "$server" 2>/dev/null || true
  wait "$server" 2>/dev/null || true
  rm -f "$log"
}
trap stop EXIT INT TERM
tries=0
until grep -q "Accepting connection" "$log"; do
  tries=$((tries + 1))
  if [ "$tries" -gt 120 ] || ! kill -0 "$server" 2>/dev/null; then
    echo "run-pvserver-test: pvserver did not start on port $port:" >&2
    cat "$log" >&2
    exit 1
  fi
  sleep 0.5
done
echo "run-pvserver-test: $ranks pvserver ranks on localhost:$port"
status=0
timeout 240 "$pvpython" "$@" --server "$port" || status=$?
echo "run-pvserver-test: client exit status $status; server log:"
cat "$log"
exit "$status"
