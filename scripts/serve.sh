#!/usr/bin/env bash
# Installs what is missing, builds lemmm-server (and the lemmm command line) in Release and serves the bundled model and trial API on
# port 8080 with every default of lemmm-server (docs/api.md "Limits"; change them with LEMMM_* variables
# or flags, e.g. scripts/serve.sh --threads 2). The Docker image runs the same binary with the same
# defaults.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install-deps.sh
bash scripts/build-server.sh
# The lemmm command line beside it (build/release/cli/lemmm, README's batch example), from the same build.
cmake --build --preset release -j "$(nproc 2>/dev/null || echo 2)" --target lemmm
exec build/release/server/lemmm-server "$@"
