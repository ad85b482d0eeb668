#!/usr/bin/env bash
# CI's short fuzzing pass: builds the targets and runs each for SECONDS (default 30).
set -euo pipefail
cd "$(dirname "$0")/.."
bash fuzz/build.sh
bash fuzz/run.sh "${1:-30}"
