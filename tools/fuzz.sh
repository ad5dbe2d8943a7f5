#!/usr/bin/env bash
# Fuzzes pixlit's input paths: configures tests/fuzz with clang (libFuzzer + ASan + UBSan)
# into <clone>/build-fuzz, builds the fuzzers and their replay drivers, runs each fuzzer for
# SECONDS (default 30) one after the other, copies new crashers into tests/fuzz/crashers/,
# then runs the replay tests (corpora + every committed crasher) with ctest.
# Exit status: non-zero if a fuzzer found a new crash, a replay test failed, or a build failed.
#   ./tools/fuzz.sh [seconds-per-harness] [harness...]     e.g. ./tools/fuzz.sh 20 raster image
# Known bugs with committed reproducers are stepped around while fuzzing
# (PIXLIT_FUZZ_SKIP_KNOWN=1, see docs/fuzzing.md) so new ones can be found; the replay tests
# run them as they are and fail until they are fixed.
set -uo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
# shellcheck source=tools/deps.sh
. "$root/tools/deps.sh"

secs=${1:-30}
shift || true
harnesses=("$@")
[ ${#harnesses[@]} -eq 0 ] && harnesses=(image raster lighting surface render)
build=$root/build-fuzz
work=$build/fuzz-work

pixlit_ensure_packages $pixlit_host_packages clang libclang-rt-14-dev || exit 1
cc=$(command -v clang || command -v clang-14 || true)
cxx=$(command -v clang++ || command -v clang++-14 || true)
if [ -z "$cc" ] || [ -z "$cxx" ]; then
  echo "pixlit fuzz.sh: clang not found" >&2
  exit 1
fi

# Replaying only (0 s, as CI does): the per-pixel kernels are compiled at
# -O0, which cut their sanitized, coverage-instrumented compile from minutes to seconds; a
# replay runs each input once, so their speed does not matter. Fuzzing compiles them optimised
# (executions per second). Switching between the two recompiles the kernels.
kernel_opts=
[ "$secs" = 0 ] && kernel_opts=-O0
if [ ! -f "$build/CMakeCache.txt" ]; then
  if ! cmake -S "$root/tests/fuzz" -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo \
      -DCMAKE_C_COMPILER="$cc" -DCMAKE_CXX_COMPILER="$cxx" -DPIXLIT_WERROR=ON \
      -DPIXLIT_PERPIXEL_KERNEL_OPTIONS="$kernel_opts" \
      >"$root/build-fuzz.configure.log" 2>&1; then
    cat "$root/build-fuzz.configure.log" >&2
    echo "pixlit fuzz.sh: CONFIGURE FAILED" >&2
    exit 1
  fi
  mv "$root/build-fuzz.configure.log" "$build/configure.log"
else
  cmake "$build" -DPIXLIT_PERPIXEL_KERNEL_OPTIONS="$kernel_opts" >/dev/null ||
    { echo "pixlit fuzz.sh: CONFIGURE FAILED" >&2; exit 1; }
fi

targets=()
for h in "${harnesses[@]}"; do
  [ -f "$root/tests/fuzz/fuzz_$h.cpp" ] || { echo "pixlit fuzz.sh: no harness $h" >&2; exit 1; }
  targets+=("pixlit-fuzz-$h" "pixlit-replay-$h")
done
if ! cmake --build "$build" --target "${targets[@]}" -j2; then
  echo "pixlit fuzz.sh: BUILD FAILED" >&2
  exit 1
fi

status=0
new_crashes=0
summary=()
for h in "${harnesses[@]}"; do
  corpus=$work/$h
  artifacts=$work/artifacts-$h
  mkdir -p "$corpus" "$artifacts"
  log=$work/$h.log
  if [ "$secs" = 0 ]; then continue; fi   # 0: replay only (libFuzzer reads 0 as "no limit")
  echo "pixlit fuzz.sh: fuzzing $h for ${secs} s"
  # -timeout/-rss_limit_mb: a hang or a memory blow-up is a finding too.
  PIXLIT_FUZZ_SKIP_KNOWN=1 "$build/pixlit-fuzz-$h" -max_total_time="$secs" -timeout=10 \
    -rss_limit_mb=2560 -malloc_limit_mb=1100 -max_len=4096 -print_final_stats=1 -artifact_prefix="$artifacts/" \
    "$corpus" "$root/tests/fuzz/corpus/$h" >"$log" 2>&1
  rc=$?
  line=$(grep -E "^#[0-9]+[[:space:]]+(DONE|pulse|NEW|REDUCE|INITED)" "$log" | tail -1 || true)
  execs=$(grep -E "stat::number_of_executed_units" "$log" | awk '{print $2}')
  for f in "$artifacts"/crash-* "$artifacts"/leak-* "$artifacts"/timeout-* "$artifacts"/oom-*; do
    [ -e "$f" ] || continue
    mkdir -p "$root/tests/fuzz/crashers/$h"
    dest=$root/tests/fuzz/crashers/$h/$(basename "$f")
    if [ ! -e "$dest" ]; then
      cp "$f" "$dest"
      echo "pixlit fuzz.sh: NEW CRASHER $dest" >&2
      new_crashes=$((new_crashes + 1))
    fi
    rm -f "$f"
  done
  if [ "$rc" -ne 0 ]; then
    status=1
    echo "pixlit fuzz.sh: $h FAILED (exit $rc); report:" >&2
    grep -E "PROPERTY VIOLATED|ERROR: |runtime error|SUMMARY" "$log" | head -5 >&2
  fi
  summary+=("$h: ${execs:-?} execs, ${line:-no stats} (rc $rc)")
done

echo "pixlit fuzz.sh: replaying corpora and crashers"
ctest --test-dir "$build" -L fuzz --output-on-failure || status=1

echo
for s in "${summary[@]}"; do echo "pixlit fuzz.sh: $s"; done
if [ "$status" -eq 0 ]; then
  echo "pixlit fuzz.sh: PASS (${secs} s per harness)"
else
  echo "pixlit fuzz.sh: FAIL (${new_crashes} new crasher(s); logs in $work)"
fi
exit "$status"
