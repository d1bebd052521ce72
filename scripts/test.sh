#!/usr/bin/env bash
# Installs what is missing, builds, and runs every test: unit tests and the live API contract tests
# (Release), the unit tests under AddressSanitizer + UndefinedBehaviorSanitizer, and the concurrency tests
# under ThreadSanitizer. .ci/run calls exactly this script.
set -euo pipefail
cd "$(dirname "$0")/.."
jobs=$(nproc 2>/dev/null || echo 2)

bash scripts/install-deps.sh
(cd tests/contract && npm ci --no-audit --no-fund --loglevel=error)

echo "== Release build and all tests (unit + contract)"
cmake --preset release -DLEMMM_BUILD_TESTS=ON -DLEMMM_BUILD_BENCH=ON -DLEMMM_BUILD_SERVER=ON
cmake --build --preset release -j "$jobs"
ctest --preset release -j "$jobs"

echo "== ASan + UBSan: unit tests"
cmake --preset asan
cmake --build --preset asan -j "$jobs"
ctest --preset asan -j "$jobs"

echo "== ThreadSanitizer: concurrency tests"
cmake --preset tsan
cmake --build --preset tsan -j "$jobs" --target concurrency_tests
ctest --preset tsan -j "$jobs"

echo "All tests passed."
