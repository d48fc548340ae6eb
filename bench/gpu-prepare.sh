#!/usr/bin/env bash
# bench/gpu-prepare.sh: run HERE (with network and Debian's -dev packages) before bench/gpu.sh.
# The GPU machine has nvcc but no network and none of libyaml/HDF5/cmocka/ocl-icd, so this builds
# sluice with the CUDA and OpenCL backends (build-gpu/) and packs into .gpu/ the executables and
# every shared library they load except glibc's and the compiler runtime's (libstdc++ and
# libgcc_s here need glibc 2.36; the binaries themselves need at most 2.35 and the GPU
# machine's own libstdc++ serves them).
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
    libstdc++.so*|libgcc_s.so*) ;;
    *) cp -L "$lib" .gpu/lib/ ;;
  esac
done
for f in .gpu/* .gpu/lib/*; do
  [ -f "$f" ] && objdump -T "$f" 2>/dev/null | grep -o 'GLIBC_2\.[0-9]*'
done | sort -t. -k2 -n -u | tail -1 > .gpu/glibc_needed
git rev-parse --short HEAD > .gpu/commit 2>/dev/null || echo unknown > .gpu/commit
du -sh .gpu
echo "gpu-prepare: the packed files need glibc $(cut -d_ -f2 .gpu/glibc_needed) or newer"
echo "gpu-prepare: .gpu/ ready (commit $(cat .gpu/commit)); carry it to the GPU machine"
