#!/usr/bin/env bash
# Install, build, and explore the default environment with the default method.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install-deps.sh
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release
cmake --build build -j"$(nproc)"
./build/bin/gvdx explore "$@"
