#!/usr/bin/env bash
# Builds the libFuzzer target of the scene loader and the overrides parser (clang, ASan + UBSan,
# in build-fuzz/) and runs it for a bounded time (docs/hardening.md).
# usage: tools/fuzz.sh [SECONDS] [libFuzzer flags ...]       (default 60 s)
# Seeds: cases/*.yaml, tests/scenes/*.yaml, tests/fuzz/seeds/ (scene + NUL + override lines);
# new inputs go to build-fuzz/corpus, crashes, leaks and timeouts to build-fuzz/crashes/
# (FUZZ_CRASHES=DIR to change). Exit status: non-zero when the fuzzer found a problem.
set -euo pipefail
cd "$(dirname "$0")/.."
secs=${1:-60}
[ $# -gt 0 ] && shift
case "$secs" in ''|*[!0-9]*) echo "fuzz.sh: SECONDS must be a whole number (got '$secs')" >&2; exit 2;; esac
cc=${FUZZ_CC:-clang}
cmake -S . -B build-fuzz -DCMAKE_C_COMPILER="$cc" -DCMAKE_BUILD_TYPE=RelWithDebInfo \
      -DSLUICE_FUZZ=ON -DSLUICE_TESTS=OFF -DSLUICE_OPENCL=OFF -DSLUICE_CUDA=OFF >/dev/null
cmake --build build-fuzz -j"$(nproc)" --target fuzz_scene
crashes=${FUZZ_CRASHES:-build-fuzz/crashes}
mkdir -p build-fuzz/corpus "$crashes"
log=build-fuzz/fuzz.log
echo "fuzz: running build-fuzz/tests/fuzz/fuzz_scene for ${secs} s (log: $log, crashes: $crashes/)"
start=$(date +%s)
set +e
ASAN_OPTIONS=${ASAN_OPTIONS:-detect_leaks=1} \
UBSAN_OPTIONS=${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1} \
  build-fuzz/tests/fuzz/fuzz_scene -max_total_time="$secs" -max_len=8192 -timeout=10 \
    -rss_limit_mb=2048 -malloc_limit_mb=1024 -dict=tests/fuzz/scene.dict -print_final_stats=1 \
    -artifact_prefix="$crashes/" "$@" build-fuzz/corpus cases tests/scenes tests/fuzz/seeds \
    >"$log" 2>&1
rc=$?
set -e
end=$(date +%s)
execs=$(sed -n 's/^stat::number_of_executed_units: *//p' "$log" | tail -1)
tail -n 25 "$log"
found=$(find "$crashes" -type f | wc -l)
echo "fuzz: ${execs:-?} executions in $((end - start)) s, exit status $rc, $found file(s) in $crashes/"
if [ "$rc" -ne 0 ]; then
  echo "fuzz: FAILED: reproduce with build-fuzz/tests/fuzz/fuzz_scene <file from $crashes/>" >&2
fi
exit "$rc"
