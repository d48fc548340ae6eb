#!/usr/bin/env bash
# Quick start: install the dependencies (Debian packages), build, run the default scene on the
# default backend (OpenCL on the first device), and draw its final state.
# Output: runs/dam_break_2d/ (snapshots, sluice.xdmf for ParaView, log.txt) and
#         runs/dam_break_2d/final.png. Re-running replaces that one folder (--force).
set -euo pipefail
cd "$(dirname "$0")/.."
tools/install-deps.sh
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release
cmake --build build -j"$(nproc)"
build/sluice run cases/dam_break_2d.yaml --out runs/dam_break_2d --force
tools/plot_snapshot.py runs/dam_break_2d --out runs/dam_break_2d/final.png
