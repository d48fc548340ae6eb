#!/usr/bin/env bash
# CI hardening checks (docs/hardening.md), run by .ci/run after tools/test.sh:
#  1. build-asan/: library, CLI and tests with ASan + UBSan (gcc, -DSLUICE_SANITIZE=ON, CUDA
#     off); the unit tests under it (LSan on, UB fatal) on the C backend and PoCL, and
#     `sluice check` of every shipped case on the C backend;
#  2. the scene fuzzer (tools/fuzz.sh: clang, libFuzzer) for FUZZ_SECONDS;
#  3. valgrind memcheck of a short run of tests/scenes/minimal.yaml with build/sluice: the C
#     backend with no suppressions, OpenCL with tools/valgrind.supp (PoCL/LLVM noise).
# Exit status: non-zero when any check fails.
# Environment: ASAN_TESTS_EXCLUDE (ctest -E regex; default: the two long physics tests, see
# docs/hardening.md; "none" runs every test), ASAN_TESTS_SKIP (SL_TEST_SKIP for the tests that
# read it, tests/test_run.h: the long physics runs inside test_bodies and the 200-step runs of
# the shipped cases in test_bitequal; "none" keeps them), FUZZ_SECONDS (default 90),
# HARDENING_HIDE_OPENCL=1 (tests take their no-device path: OCL_ICD_VENDORS -> empty folder).
set -euo pipefail
cd "$(dirname "$0")/.."
exclude=${ASAN_TESTS_EXCLUDE:-^(test_channel_flows|test_validation)$}
skip=${ASAN_TESTS_SKIP:-test_fixed_cylinder_array,test_settling_sphere_array,test_shifting_next_to_body,*.yaml}
fuzz_seconds=${FUZZ_SECONDS:-90}
t0=$(date +%s)
stage_t=$t0
stage() {
  local now
  now=$(date +%s)
  echo "== ci-hardening: $* (stage start at +$((now - t0)) s; previous stage $((now - stage_t)) s)"
  stage_t=$now
}
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT

stage "1/3 sanitizer build: build-asan (gcc, ASan + UBSan + float-cast-overflow, CUDA off)"
cmake -S . -B build-asan -DCMAKE_BUILD_TYPE=RelWithDebInfo -DSLUICE_SANITIZE=ON -DSLUICE_CUDA=OFF >/dev/null
cmake --build build-asan -j"$(nproc)"

# intercept_tls_get_addr=0: GCC 12's libasan (Debian 12) takes a malloc'd dynamic-TLS block that
# happens to start 16 bytes past a page for a pre-2.25 glibc TLS header and reads a bogus range
# from it; LeakSanitizer's tracer then dies at exit with "Tracer caught signal 11" although
# nothing leaked (google/sanitizers#1322, fixed in LLVM 17 / GCC 14). PoCL's and LLVM's dynamic
# TLS made test_bitequal hit this on every run from 2026-12-25 (docs/hardening.md).
export ASAN_OPTIONS=detect_leaks=1:check_initialization_order=1:strict_init_order=1:detect_invalid_pointer_pairs=1:intercept_tls_get_addr=0
export UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
if [ "${HARDENING_HIDE_OPENCL:-0}" = 1 ]; then
  mkdir -p "$tmp/no-icd"
  export OCL_ICD_VENDORS="$tmp/no-icd"
  echo "ci-hardening: OpenCL hidden (OCL_ICD_VENDORS=$OCL_ICD_VENDORS): OpenCL tests skip"
else
  echo "ci-hardening: OpenCL visible under ASan:"
  build-asan/sluice devices | sed 's/^/  /' || echo "  (no OpenCL device: OpenCL tests skip)"
fi
stage "1/3 unit tests under ASan + UBSan + LSan (excluded: ${exclude}; left out inside tests: ${skip})"
# as many tests at a time as there are cores, with passive OpenMP waits (tests/CMakeLists.txt).
# Measured on the 2-core CI machine together with the tests left out: 1240 s -> 300 s
# (docs/hardening.md); how much of that each change gives was not measured.
ctest_args=(--test-dir build-asan --output-on-failure --timeout 1800 -j"$(nproc)")
[ "$exclude" = none ] || ctest_args+=(-E "$exclude")
if [ "$skip" = none ]; then skip_env=(); else skip_env=(SL_TEST_SKIP="$skip"); fi
env "${skip_env[@]}" ctest "${ctest_args[@]}" || { echo "ci-hardening: FAILED: unit tests under ASan + UBSan + LSan (ctest's list above)" >&2; exit 1; }
stage "1/3 sluice check of every shipped case under ASan + UBSan (C backend)"
for f in cases/*.yaml; do
  build-asan/sluice check "$f" --backend c >"$tmp/check.log" 2>&1 || { cat "$tmp/check.log"; echo "ci-hardening: FAILED: sluice check $f under ASan" >&2; exit 1; }
  echo "  $f: $(sed -n 's/^particles: \([0-9]*\).*/\1 particles/p' "$tmp/check.log"), OK"
done

stage "2/3 scene fuzzer for ${fuzz_seconds} s"
tools/fuzz.sh "$fuzz_seconds"

stage "3/3 valgrind memcheck: build/sluice run tests/scenes/minimal.yaml"
cmake -S . -B build >/dev/null
cmake --build build -j"$(nproc)" --target sluice
vg=(valgrind --error-exitcode=99 --leak-check=full --show-leak-kinds=definite,indirect
    --errors-for-leak-kinds=definite,indirect)
run_vg() {   # backend, steps, extra valgrind flags...
  local backend=$1 steps=$2
  shift 2
  echo "ci-hardening: valgrind, --backend $backend, $steps steps"
  if ! "${vg[@]}" "$@" build/sluice run tests/scenes/minimal.yaml --backend "$backend" \
        --out "$tmp/vg-$backend" --quiet --max-steps "$steps" >"$tmp/vg-$backend.log" 2>&1; then
    cat "$tmp/vg-$backend.log"
    echo "ci-hardening: FAILED: valgrind memcheck on --backend $backend" >&2
    exit 1
  fi
  grep -E "ERROR SUMMARY|definitely lost|indirectly lost|suppressed:" "$tmp/vg-$backend.log" | sed 's/^/  /'
}
run_vg c 200 --track-origins=yes --num-callers=30
if [ "${HARDENING_HIDE_OPENCL:-0}" != 1 ] && build/sluice devices >/dev/null 2>&1; then
  # no kernel cache: PoCL compiles under valgrind every time (deterministic, ~1.5 min)
  POCL_KERNEL_CACHE=0 run_vg opencl 20 --suppressions=tools/valgrind.supp --num-callers=50
else
  echo "ci-hardening: no OpenCL device: valgrind of the OpenCL backend not run"
fi
stage "done: all hardening checks passed in $(( $(date +%s) - t0 )) s"
