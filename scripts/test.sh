#!/usr/bin/env bash
# Installs what is missing, builds, and runs every test: the shell blocks of README.md, docs/cli.md and
# docs/operations.md as a user runs them (scripts/check_docs.py), unit tests and the live API contract tests
# (Release), then a build without the server (the command line and its tests, no cpp-httplib), the web
# app's browser tests (Release server, Debian's Chromium) and the check that the committed web bundle is
# the build of web/src; the same unit and contract tests under AddressSanitizer +
# UndefinedBehaviorSanitizer; the concurrency tests under ThreadSanitizer; each libFuzzer target for
# LEMMM_FUZZ_SECONDS (default 30) under ASan + UBSan; then the container image (scripts/container-test.sh),
# the deployment files (scripts/validate-deploy.sh) and three replicas behind nginx under faults
# (scripts/replica-test.sh). .ci/run calls exactly this script.
set -euo pipefail
cd "$(dirname "$0")/.."
jobs=$(nproc 2>/dev/null || echo 2)
start=$SECONDS
stage() { echo "== $1 ($((SECONDS - start)) s so far)"; }

bash scripts/install-deps.sh
(cd tests/contract && npm ci --no-audit --no-fund --loglevel=error)
(cd tests/browser && npm ci --no-audit --no-fund --loglevel=error)

stage "The documents' examples, as a new user runs them from this clone: README.md, docs/cli.md, docs/operations.md"
# First, while the clone is as a user gets it: README's serve command builds the server and the CLI,
# which the release build below then reuses.
python3 scripts/check_docs.py
# ... and the check itself fails on a broken example: each of the three blocks here must fail it.
if out=$(python3 scripts/check_docs.py tests/data/doc_check/broken.md); then echo "check_docs passed broken examples" >&2; exit 1; fi
grep -q "doc-check: 0 passed, 3 failed, 0 skipped" <<<"$out" || { echo "$out" >&2; exit 1; }

stage "Release build and all tests (unit + contract)"
cmake --preset release -DLEMMM_BUILD_TESTS=ON -DLEMMM_BUILD_BENCH=ON -DLEMMM_BUILD_SERVER=ON
cmake --build --preset release -j "$jobs"
ctest --preset release -j "$jobs" -LE browser

stage "Without the server: -DLEMMM_BUILD_SERVER=OFF builds the command line and runs its tests (no cpp-httplib)"
cmake --preset no-server
if grep -q '^HTTPLIB' build/no-server/CMakeCache.txt; then echo "the no-server build looked for cpp-httplib" >&2; exit 1; fi
cmake --build --preset no-server -j "$jobs"
build/no-server/tests/cli/cli_tests --gtest_brief=1

stage "Web app: browser tests (headless Chromium) and the committed bundle"
ctest --preset release -L browser
bash scripts/check-web.sh

stage "ASan + UBSan: unit and contract tests"
cmake --preset asan
cmake --build --preset asan -j "$jobs"
ctest --preset asan -j "$jobs"

stage "ThreadSanitizer: concurrency tests"
cmake --preset tsan
cmake --build --preset tsan -j "$jobs" --target concurrency_tests
ctest --preset tsan -j "$jobs"

stage "libFuzzer (ASan + UBSan): request parser and validator, model loader"
bash scripts/fuzz.sh "${LEMMM_FUZZ_SECONDS:-30}"

stage "Container image: podman build of the Dockerfile, run by chroot"
bash scripts/container-test.sh

stage "Deployment files: Kubernetes manifests, compose, nginx"
bash scripts/validate-deploy.sh

stage "Three replicas behind nginx: SIGKILL and a rolling restart under load"
bash scripts/replica-test.sh 20

echo "All tests passed in $((SECONDS - start)) s."
