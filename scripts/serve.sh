#!/usr/bin/env bash
# Installs what is missing, builds lemmm-server in Release and serves the bundled model on port 8080
# (override with LEMMM_PORT or pass lemmm-server flags, e.g. scripts/serve.sh --threads 2).
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install-deps.sh
cmake --preset release -DLEMMM_BUILD_SERVER=ON
cmake --build --preset release -j "$(nproc 2>/dev/null || echo 2)" --target lemmm-server
exec build/release/server/lemmm-server --port "${LEMMM_PORT:-8080}" "$@"
