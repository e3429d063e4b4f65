#!/usr/bin/env bash
# The README's test command (and CI's, .ci/run): installs what is needed, then runs every test
# once, each in the tree it needs:
#   - the Release tree builds vst and the validation test programs and runs the validation
#     tests that are not slow (the manifest's comparisons at full speed); it is also the tree
#     that is packaged (.ci/package);
#   - the sanitizer tree (.ci/sanitize: -O1 with ASan + UBSan, warnings as errors)
#     builds and runs the unit and regression tests;
#   - the fuzz tree (.ci/fuzz ci: clang, fixed seed and executions, about 15 s per target)
#     fuzzes every reader.
# No test program is built twice. Prints each phase's wall time, and the table of all phases at
# the end (also when a phase fails). `cmake --build build` alone still builds every test
# program for a local `ctest --test-dir build -LE slow`.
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
phase "build (Release: vst, validation)" cmake --build build --target vst_validation_tests -j2
phase "validation tests (Release)" ctest --test-dir build -L validation -LE slow --output-on-failure -j2
phase "unit+regression (ASan+UBSan)" bash .ci/sanitize
phase "package (.deb) check" bash .ci/package build
phase "fuzz build + ci runs" bash .ci/fuzz ci
