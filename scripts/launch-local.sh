#!/usr/bin/env bash
# Starts N ranks of a planmae command on this machine with torchrun's variables (WORLD_SIZE,
# RANK, LOCAL_RANK, MASTER_ADDR=127.0.0.1, MASTER_PORT), for machines without torchrun.
# Exits with the first failing rank's status (the others get 15 s to exit); rank 0's output is
# shown, the others go to LOG_DIR/rank-R.log when LOG_DIR is set, else are shown too.
# Usage: scripts/launch-local.sh N COMMAND [ARGS...]
#   scripts/launch-local.sh 2 target/release/planmae --threads 1 pretrain --data D --out R
# Environment: MASTER_PORT (default: a free port), LOG_DIR.
set -uo pipefail
if [ $# -lt 2 ] || ! [[ "$1" =~ ^[0-9]+$ ]] || [ "$1" -lt 1 ]; then
  echo "usage: scripts/launch-local.sh N COMMAND [ARGS...]" >&2
  exit 2
fi
N=$1
shift
PORT=${MASTER_PORT:-$(python3 -c 'import socket; s=socket.socket(); s.bind(("127.0.0.1", 0)); print(s.getsockname()[1])')}
pids=()
for ((r = 0; r < N; r++)); do
  if [ -n "${LOG_DIR:-}" ] && [ "$r" -gt 0 ]; then
    mkdir -p "$LOG_DIR"
    WORLD_SIZE=$N RANK=$r LOCAL_RANK=$r MASTER_ADDR=127.0.0.1 MASTER_PORT=$PORT \
      "$@" >"$LOG_DIR/rank-$r.log" 2>&1 &
  else
    WORLD_SIZE=$N RANK=$r LOCAL_RANK=$r MASTER_ADDR=127.0.0.1 MASTER_PORT=$PORT "$@" &
  fi
  pids+=($!)
done
status=0
timer=
declare -A running
for p in "${pids[@]}"; do running[$p]=1; done
while [ "${#running[@]}" -gt 0 ]; do
  wait -n -p done_pid "${!running[@]}"
  rc=$?
  unset "running[$done_pid]"
  if [ "$rc" -ne 0 ] && [ "$status" -eq 0 ]; then
    status=$rc
    # One rank failed: the others fail at their next collective and say which rank was lost;
    # give them 15 s to, then stop them (a rank stuck in the rendezvous would wait for
    # train.dist_timeout_s).
    ( sleep 15; kill "${!running[@]}" 2>/dev/null ) &
    timer=$!
  fi
done
[ -n "$timer" ] && kill "$timer" 2>/dev/null
exit "$status"
