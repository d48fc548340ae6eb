#!/usr/bin/env bash
# Builds sluice and runs the whole test suite (cmocka tests under ctest), one test at a time:
# each test already uses both cores through OpenMP or PoCL.
set -euo pipefail
cd "$(dirname "$0")/.."
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release
cmake --build build -j"$(nproc)"
cd build
ctest --output-on-failure --timeout 1800 "$@"
