#!/usr/bin/env bash
# Builds lemmm-server in Release (build/release/server/lemmm-server). Used by scripts/serve.sh and by the
# Dockerfile, so that the container runs the very binary the README's serve command runs. Extra
# arguments go to CMake's configure step (the Dockerfile passes -DLEMMM_DATA_DIR=...).
set -euo pipefail
cd "$(dirname "$0")/.."
cmake --preset release -DLEMMM_BUILD_SERVER=ON "$@"
cmake --build --preset release -j "$(nproc 2>/dev/null || echo 2)" --target lemmm-server
