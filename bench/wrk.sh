#!/usr/bin/env bash
# Load test of lemmm-server with wrk on the bundled trial (docs/performance.md).
#   bench/wrk.sh [path=/forces] [connections=16] [duration=20s] [server threads=2]
set -euo pipefail
cd "$(dirname "$0")/.."
path=${1:-/forces}
conns=${2:-16}
dur=${3:-20s}
threads=${4:-2}
port=18931
build/release/server/lemmm-server --port "$port" --threads "$threads" --host 127.0.0.1 2>/dev/null &
pid=$!
trap 'kill $pid 2>/dev/null || true' EXIT
for _ in $(seq 50); do curl -fs "http://127.0.0.1:$port/healthz" >/dev/null && break; sleep 0.1; done
echo "wrk -t2 -c$conns -d$dur POST $path (bundled 69-frame trial), server --threads $threads"
LEMMM_PATH="$path" wrk -t2 -c"$conns" -d"$dur" --latency -s bench/post_trial.lua "http://127.0.0.1:$port" | tail -n 1
