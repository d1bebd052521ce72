#!/usr/bin/env bash
# Builds the libFuzzer targets it runs (Clang, ASan + UBSan: the "fuzz" preset) and runs each for SECONDS
# (default 60) on its seed corpus in fuzz/corpus/. New inputs go to build/fuzz/corpus-work/ (the seed
# corpus in the repository is never modified); a crash leaves its input in build/fuzz/artifacts/ and
# fails the script. Usage: scripts/fuzz.sh [SECONDS] [TARGET...]
set -euo pipefail
cd "$(dirname "$0")/.."
seconds=${1:-60}
shift || true
targets=("$@")
((${#targets[@]})) || targets=(fuzz_request fuzz_parts fuzz_model fuzz_storage fuzz_external_loads fuzz_osim_bodies fuzz_c3d)
jobs=$(nproc 2>/dev/null || echo 2)

cmake --preset fuzz >/dev/null
cmake --build --preset fuzz -j "$jobs" --target "${targets[@]}"
mkdir -p build/fuzz/artifacts
for t in "${targets[@]}"; do
  seeds=fuzz/corpus/${t#fuzz_}
  work=build/fuzz/corpus-work/${t#fuzz_}
  mkdir -p "$work"
  extra=()
  [[ -f fuzz/${t#fuzz_}.dict ]] && extra+=(-dict="fuzz/${t#fuzz_}.dict")
  echo "== $t: ${seconds} s on $seeds"
  log=build/fuzz/$t.log
  if ! build/fuzz/fuzz/"$t" -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 -max_len=65536 \
        -print_final_stats=1 -artifact_prefix=build/fuzz/artifacts/"$t"- "${extra[@]}" "$work" "$seeds" >"$log" 2>&1; then
    tail -60 "$log"
    echo "fuzz: $t FAILED (input in build/fuzz/artifacts/)"
    exit 1
  fi
  grep -E "^(stat::number_of_executed_units|stat::peak_rss_mb|Done)" "$log" | sed "s/^/  $t: /"
done
echo "fuzz: no crash, leak, hang or sanitizer report"
