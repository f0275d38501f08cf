#!/usr/bin/env bash
# Regenerates the golden images in tests/golden from tests/golden/cases.txt with the release build. Run it ON
# PURPOSE only: after a change that is meant to alter pictures, having looked at the new images (the old ones stay
# in git to compare). Never to make a failing test pass.
#   scripts/update_golden.sh [CASE ...]     (default: every case)
set -euo pipefail
cd "$(dirname "$0")/.."
exe=build/release/src/lucerna
assets=${LUCERNA_ASSETS:-$(cd .. && pwd)/shared/assets}
[ -x "$exe" ] || { echo "update_golden: build the release preset first" >&2; exit 1; }
while read -r name args; do
  case "$name" in ''|'#'*) continue ;; esac
  if [ $# -gt 0 ] && [[ " $* " != *" $name "* ]]; then continue; fi
  a=${args//nanosuit/$assets/nanosuit/nanosuit.obj}
  a=${a//assets:/$assets/}
  # shellcheck disable=SC2086
  "$exe" render -q -o "tests/golden/$name.png" $a
  echo "update_golden: tests/golden/$name.png"
done < tests/golden/cases.txt
