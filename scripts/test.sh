#!/usr/bin/env bash
# Sets everything up and runs the whole test suite: release build (all labels: unit, gl, assets, app), then the
# ASan/UBSan build (unit, assets, gl) and a short fuzzing run of the parsers.
#   LUCERNA_QUICK=1   release tests only (no sanitizer build, no fuzzing)
#   LUCERNA_FUZZ_SECONDS=N   seconds per fuzz target (default 20)
set -euo pipefail
cd "$(dirname "$0")/.."
start=$SECONDS phase_start=$SECONDS phase_name="setup and format check" summary=""
# "== NAME": the next phase; the summary at the end says where CI's time went.
phase() {
  summary+=$(printf '\n  %-34s %5d s' "$phase_name" $((SECONDS - phase_start)))
  phase_name=$1 phase_start=$SECONDS
  echo "== $1 (at $((SECONDS - start)) s)"
}
trap 'phase end; echo "== time per phase:$summary"; echo "  total $((SECONDS - start)) s"' EXIT
scripts/setup.sh
jobs=$(nproc)
scripts/format.sh --check

phase "release build"
cmake --preset release >/dev/null
cmake --build --preset release -j "$jobs"
phase "release tests"
ctest --preset release -j "$jobs"

if [ "${LUCERNA_QUICK:-0}" = 1 ]; then exit 0; fi

phase "sanitizer build (ASan + UBSan)"
cmake --preset asan >/dev/null
cmake --build --preset asan -j "$jobs"
phase "sanitizer tests"
# Mesa keeps allocations alive until exit, which LeakSanitizer reports as leaks: leak checks for CPU-only tests.
ASAN_OPTIONS=detect_leaks=1 UBSAN_OPTIONS=print_stacktrace=1 ctest --preset asan -j "$jobs" -L 'unit|assets' -LE gl
ASAN_OPTIONS=detect_leaks=0 UBSAN_OPTIONS=print_stacktrace=1 ctest --preset asan -j "$jobs" -L gl

if [ -x scripts/fuzz.sh ]; then
  phase "fuzzing (build and run)"
  scripts/fuzz.sh "${LUCERNA_FUZZ_SECONDS:-20}"
fi
echo "== all tests passed"
