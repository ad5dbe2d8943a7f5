#!/usr/bin/env bash
# Builds pixlit with the release preset into <clone>/build and runs the whole test suite with
# ctest. Installs missing Debian packages when run as root (otherwise names them). Works from
# any directory. Extra arguments go to ctest, e.g. ./tools/test.sh -L core
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
# shellcheck source=tools/deps.sh
. "$root/tools/deps.sh"

start=$(date +%s)
pixlit_ensure_packages $pixlit_test_packages
pixlit_configure_release "$root"
echo "pixlit: building $root/build (release preset)"
if ! (cd "$root" && cmake --build --preset release); then
  echo "pixlit test.sh: BUILD FAILED" >&2
  exit 1
fi
log=$root/build/Testing/test-sh.log
mkdir -p "$(dirname "$log")"
status=0
(cd "$root" && ctest --preset release "$@") 2>&1 | tee "$log" || status=$?
summary=$(grep -E "tests passed, [0-9]+ tests? failed" "$log" | tail -1 || true)
secs=$(( $(date +%s) - start ))
echo
if [ "$status" -eq 0 ]; then
  echo "pixlit test.sh: PASS - ${summary:-no summary} (${secs} s; log $log)"
else
  echo "pixlit test.sh: FAIL - ${summary:-ctest failed} (${secs} s; log $log)"
fi
exit "$status"
