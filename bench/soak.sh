#!/usr/bin/env bash
# Soak test: wrk on POST /forces (bundled trial) for DURATION after a WARMUP, sampling the server's
# resident memory every 10 s. Passes if RSS at the end is at most 5 % above RSS at the end of the warm-up
# (allocator pools and thread stacks have reached their working size by then).
#   bench/soak.sh [duration_s=600] [connections=64] [warmup_s=60] [server threads=2]
set -euo pipefail
cd "$(dirname "$0")/.."
dur=${1:-600}
conns=${2:-64}
warm=${3:-60}
threads=${4:-2}
port=${LEMMM_BENCH_PORT:-18932}
source bench/lib.sh
start_server "$port" "$threads" /dev/null --log-requests off
rss() { awk '/VmRSS/ {print $2}' /proc/$pid/status; }
echo "warm-up: ${warm} s at $conns connections"
LEMMM_PATH=/forces wrk -t2 -c"$conns" -d"${warm}s" --timeout 10s -s bench/post_trial.lua "http://127.0.0.1:$port" | tail -n 1
base=$(rss)
echo "soak: ${dur} s at $conns connections; RSS after warm-up ${base} kB"
LEMMM_PATH=/forces wrk -t2 -c"$conns" -d"${dur}s" --timeout 10s --latency -s bench/post_trial.lua "http://127.0.0.1:$port" \
  > build/soak-wrk.txt &
wrkpid=$!
max=$base
t=0
while kill -0 $wrkpid 2>/dev/null; do
  sleep 10
  t=$((t + 10))
  r=$(rss)
  ((r > max)) && max=$r
  echo "  t=${t}s RSS ${r} kB"
done
wait $wrkpid
tail -n 1 build/soak-wrk.txt
end=$(rss)
growth=$(awk -v a="$base" -v b="$end" 'BEGIN {printf "%.2f", (b - a) * 100 / a}')
echo "soak: RSS ${base} kB after warm-up, ${end} kB at the end (max ${max} kB): growth ${growth} %"
awk -v g="$growth" 'BEGIN {exit !(g <= 5)}' || { echo "soak.sh: RSS grew more than 5 %"; exit 1; }
grep -q "non-2xx 0, socket errors 0 " build/soak-wrk.txt || { echo "soak.sh: errors under load"; exit 1; }
