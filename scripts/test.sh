#!/usr/bin/env bash
# Sets everything up and runs the whole test suite: release build (all labels: unit, gl, assets, app), then the
# ASan/UBSan build (unit, assets, gl) and a short fuzzing run of the parsers.
#   LUCERNA_QUICK=1   release tests only (no sanitizer build, no fuzzing)
#   LUCERNA_FUZZ_SECONDS=N   seconds per fuzz target (default 20)
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/setup.sh
jobs=$(nproc)
scripts/format.sh --check

echo "== release build"
cmake --preset release >/dev/null
cmake --build --preset release -j "$jobs"
echo "== release tests"
ctest --preset release -j "$jobs"

if [ "${LUCERNA_QUICK:-0}" = 1 ]; then exit 0; fi

echo "== sanitizer build (ASan + UBSan)"
cmake --preset asan >/dev/null
cmake --build --preset asan -j "$jobs"
echo "== sanitizer tests"
# Mesa keeps allocations alive until exit, which LeakSanitizer reports as leaks: leak checks for CPU-only tests.
ASAN_OPTIONS=detect_leaks=1 UBSAN_OPTIONS=print_stacktrace=1 ctest --preset asan -j "$jobs" -L 'unit|assets' -LE gl
ASAN_OPTIONS=detect_leaks=0 UBSAN_OPTIONS=print_stacktrace=1 ctest --preset asan -j "$jobs" -L gl

if [ -x scripts/fuzz.sh ]; then
  echo "== fuzzing"
  scripts/fuzz.sh "${LUCERNA_FUZZ_SECONDS:-20}"
fi
echo "== all tests passed"
