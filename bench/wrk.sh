#!/usr/bin/env bash
# Load test of lemmm-server with wrk on the bundled trial (docs/performance.md). Fails (exit 1) if any
# response is not 2xx or any socket error occurs.
#   bench/wrk.sh [path=/forces] [connections=64] [duration=60s] [server threads=2]
set -euo pipefail
cd "$(dirname "$0")/.."
path=${1:-/forces}
conns=${2:-64}
dur=${3:-60s}
threads=${4:-2}
port=${LEMMM_BENCH_PORT:-18931}
source bench/lib.sh
start_server "$port" "$threads" /dev/null --log-requests off
echo "wrk -t2 -c$conns -d$dur --timeout 10s POST $path (bundled 69-frame trial), server --threads $threads"
out=$(LEMMM_PATH="$path" wrk -t2 -c"$conns" -d"$dur" --timeout 10s --latency -s bench/post_trial.lua "http://127.0.0.1:$port" | tail -n 1)
echo "$out"
echo "server: $(grep -E 'VmRSS|VmHWM' /proc/$pid/status | tr -s ' \n' ' ')"
[[ "$out" == *"non-2xx 0, socket errors 0 "* ]] || { echo "wrk.sh: errors under load"; exit 1; }
