#!/usr/bin/env bash
# The README's test command (and CI's, .ci/run): installs what is needed, builds VST, runs the
# test suite (not the slow validation runs), then the sanitizer build's unit and regression
# tests (.ci/sanitize) and a short, reproducible fuzz run of every reader (.ci/fuzz ci: fixed
# seed and executions, about 30 s per target).
set -euo pipefail
cd "$(dirname "$0")/.."
bash cmake/install-deps.sh
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release
cmake --build build -j2
ctest --test-dir build -LE slow --output-on-failure -j2
bash .ci/sanitize
bash .ci/fuzz ci
