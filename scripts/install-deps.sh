#!/usr/bin/env bash
# The single list of Debian 12 packages lemmm needs to build, test, benchmark and serve.
# README's two commands, .ci/run and the Dockerfile all call this script.
# Usage: scripts/install-deps.sh            (build + run + test + benchmark + fuzz)
#        scripts/install-deps.sh --server   (only what building lemmm-server needs; the Dockerfile's build stage)
#        scripts/install-deps.sh --runtime  (only what the server needs at run time; the Dockerfile's final stage)
set -euo pipefail

SERVER_PACKAGES=(
  build-essential cmake pkg-config ninja-build
  libeigen3-dev            # linear algebra (header-only)
  coinor-libipopt-dev      # reference NLP solver (Ipopt 3.11 with MUMPS)
  libblas-dev liblapack-dev  # ipopt.pc links -llapack -lblas; coinor-libipopt-dev brings only the .so.3 runtimes
  libcpp-httplib-dev       # HTTP server (built with zlib and brotli: gzip/br responses)
  nlohmann-json3-dev       # JSON
  libtinyxml2-dev          # OpenSim ScaleSet files (subjects)
  libssl-dev               # libcrypto: SHA-256 of the model file (a response's provenance)
)
BUILD_PACKAGES=(
  "${SERVER_PACKAGES[@]}"
  clang libclang-rt-14-dev # libFuzzer targets (fuzz/, scripts/fuzz.sh)
  libgtest-dev libgmock-dev googletest   # unit tests
  libbenchmark-dev         # Google Benchmark
  curl ca-certificates     # contract tests and README example
  wrk                      # HTTP load benchmarks (bench/), scripts/replica-test.sh
  nginx                    # scripts/replica-test.sh (deploy/nginx/nginx.conf), scripts/validate-deploy.sh
  mmdebstrap podman        # scripts/container-test.sh: Debian 12 base, image build (no Docker engine needed)
  python3 python3-matplotlib   # docs/validation.md plots (scripts/plot_validation.py)
  python3-scipy            # tests/data/signal/make_butterworth.py: the filters' reference (SciPy 1.10.1)
  python3-requests         # tests/contract: the 413 of an over-limit body as Python's requests reads it
  chromium                 # the web app's browser tests (tests/browser) and scripts/screenshots.sh
)
RUNTIME_PACKAGES=(coinor-libipopt1v5 libcpp-httplib0.11 libtinyxml2-9 libssl3)  # the Dockerfile's final stage (health check: lemmm-server --probe)

if [[ "${1:-}" == "--runtime" ]]; then
  wanted=("${RUNTIME_PACKAGES[@]}")
elif [[ "${1:-}" == "--server" ]]; then
  wanted=("${SERVER_PACKAGES[@]}")
else
  wanted=("${BUILD_PACKAGES[@]}")
fi

missing=()
for p in "${wanted[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
# Node.js and npm run the API contract tests; a machine that already has them (any version >= 18) keeps its own.
if [[ -z "${1:-}" ]] && ! command -v npm >/dev/null 2>&1; then
  missing+=(nodejs npm)
fi

if ((${#missing[@]})); then
  SUDO=""
  [[ $(id -u) -ne 0 ]] && SUDO="sudo"
  export DEBIAN_FRONTEND=noninteractive
  $SUDO apt-get update -qq
  $SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
fi
echo "install-deps: all packages present"
