#!/usr/bin/env bash
# The README's test command (and CI's, .ci/run): installs what is needed, builds VST with its
# tests, runs the test suite (not the slow validation runs), then the sanitizer build's unit and
# regression tests (.ci/sanitize) and a short, reproducible fuzz run of every reader (.ci/fuzz ci:
# fixed seed and executions, about 30 s per target). Prints each phase's wall time, and the
# table of all phases at the end (also when a phase fails).
set -euo pipefail
cd "$(dirname "$0")/.."
timings=()
summary() {
  echo "---- phases (wall time) ----"
  for t in "${timings[@]}"; do echo "$t"; done
  echo "total $SECONDS s"
}
trap summary EXIT
phase() {  # phase NAME COMMAND...
  local name=$1 t0=$SECONDS
  shift
  echo "==== $name ===="
  "$@"
  timings+=("$(printf '%-28s %6d s' "$name" $((SECONDS - t0)))")
  echo "==== $name: $((SECONDS - t0)) s ===="
}
phase "install dependencies" bash cmake/install-deps.sh
phase "configure (Release)" cmake -S . -B build -DCMAKE_BUILD_TYPE=Release -DVST_TESTS=ON
phase "build (Release)" cmake --build build -j2
phase "tests (Release, -LE slow)" ctest --test-dir build -LE slow --output-on-failure -j2
phase "sanitizer build + tests" bash .ci/sanitize
phase "package (.deb) check" bash .ci/package build
phase "fuzz build + ci runs" bash .ci/fuzz ci
