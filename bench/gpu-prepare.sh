#!/usr/bin/env bash
# bench/gpu-prepare.sh: run HERE (with network and Debian's -dev packages) before bench/gpu.sh.
# The GPU machine has nvcc but no network and none of libyaml/HDF5/cmocka/ocl-icd, so this builds
# sluice with the CUDA and OpenCL backends (build-gpu/) and packs into .gpu/ the executables,
# every shared library they load except glibc's own (the GPU machine's newer glibc runs them),
# and the path of this checkout (the tests read cases/ from it).
# Then: device run with command "bash bench/gpu.sh" and carry [".gpu"].
set -euo pipefail
cd "$(dirname "$0")/.."
tools/install-deps.sh
cmake -S . -B build-gpu -DCMAKE_BUILD_TYPE=Release -DSLUICE_CUDA=ON
cmake --build build-gpu -j"$(nproc)"
rm -rf .gpu
mkdir -p .gpu/lib
bins=(build-gpu/sluice build-gpu/sluice_bench build-gpu/tests/test_bitequal build-gpu/tests/test_kernels)
cp "${bins[@]}" .gpu/
for b in "${bins[@]}"; do
  ldd "$b" | awk '$3 ~ /^\// {print $3}'
done | sort -u | while read -r lib; do
  case "$(basename "$lib")" in
    libc.so*|libm.so*|libdl.so*|librt.so*|libpthread.so*|libresolv.so*|ld-linux*) ;;
    *) cp -L "$lib" .gpu/lib/ ;;
  esac
done
pwd > .gpu/source_dir
git rev-parse --short HEAD > .gpu/commit 2>/dev/null || echo unknown > .gpu/commit
du -sh .gpu
echo "gpu-prepare: .gpu/ ready (commit $(cat .gpu/commit)); carry it to the GPU machine"
