# Sourced by the bench scripts. start_server PORT THREADS LOGFILE [FLAGS...]: starts the Release
# lemmm-server on 127.0.0.1:PORT in the background (pid in $pid, stopped when the script exits) and waits
# until GET /healthz answers.
start_server() {
  local port=$1 threads=$2 log=$3
  shift 3
  build/release/server/lemmm-server --port "$port" --threads "$threads" --host 127.0.0.1 "$@" 2>"$log" &
  pid=$!
  trap 'kill $pid 2>/dev/null || true; eval "${cleanup:-:}"' EXIT
  for _ in $(seq 50); do curl -fs "http://127.0.0.1:$port/healthz" >/dev/null && return 0; sleep 0.1; done
  echo "lemmm-server did not answer /healthz on port $port" >&2
  return 1
}
