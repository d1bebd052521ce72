#!/usr/bin/env bash
# A 100 000-frame POST /forces (outputs: force) against a server with default limits: time, response
# size and the server's peak resident memory (VmHWM). Fails if the answer is not a complete 200 with
# every frame, or if the peak exceeds 1 GiB.
#   bench/large_trial.sh [frames=100000] [server threads=2]
set -euo pipefail
cd "$(dirname "$0")/.."
frames=${1:-100000}
threads=${2:-2}
port=${LEMMM_BENCH_PORT:-18933}
tmp=$(mktemp -d)
cleanup='rm -rf "$tmp"'
trap "$cleanup" EXIT
/usr/bin/env python3 - "$frames" "$tmp/trial.json" <<'PY'
import json, sys
n, out = int(sys.argv[1]), sys.argv[2]
t = json.load(open("data/trials/winter_gait.json"))
m = len(t["time"]); step = (t["time"][-1] - t["time"][0]) / (m - 1); period = t["time"][-1] - t["time"][0] + step
body = {"time": [round(t["time"][i % m] + (i // m) * period, 6) for i in range(n)], "outputs": ["force"]}
for blk in ("coordinates", "speeds", "torques"):
    body[blk] = {k: [v[i % m] for i in range(n)] for k, v in t[blk].items()}
for k in ("units", "foot_angles"):
    if k in t: body[k] = t[k]
json.dump(body, open(out, "w"), separators=(",", ":"))
PY
echo "request: $frames frames, $(stat -c %s "$tmp/trial.json") bytes"
source bench/lib.sh
start_server "$port" "$threads" "$tmp/server.log"
echo "server before: $(grep -E 'VmRSS|VmHWM' /proc/$pid/status | tr -s ' \n' ' ')"
curl -sS -o "$tmp/out.json" -w "status %{http_code}, %{size_download} bytes in %{time_total} s (first byte after %{time_starttransfer} s)\n" \
  -H 'Content-Type: application/json' --data-binary @"$tmp/trial.json" "http://127.0.0.1:$port/forces"
hwm=$(awk '/VmHWM/ {print $2}' /proc/$pid/status)
echo "server after: $(grep -E 'VmRSS|VmHWM' /proc/$pid/status | tr -s ' \n' ' ')"
grep '"msg":"request"' "$tmp/server.log" | tail -n 1
/usr/bin/env python3 - "$frames" "$tmp/out.json" <<'PY'
import json, sys
n = int(sys.argv[1]); r = json.load(open(sys.argv[2]))
assert len(r["time"]) == n and len(r["frames"]["status"]) == n, "frames missing"
assert all(len(m["force"]) == n and set(m) == {"force"} for m in r["muscles"].values()), "force series incomplete"
from collections import Counter
print("response: %d frames, statuses %s" % (n, dict(Counter(r["frames"]["status"]))))
PY
awk -v h="$hwm" 'BEGIN {exit !(h <= 1048576)}' || { echo "large_trial.sh: peak RSS ${hwm} kB above 1 GiB"; exit 1; }
echo "peak RSS ${hwm} kB (limit 1048576 kB)"
