#!/usr/bin/env bash
# Installs everything sluice needs from Debian's packages (run as root on Debian 12).
set -euo pipefail
pkgs=(build-essential cmake pkg-config
      ocl-icd-opencl-dev opencl-headers pocl-opencl-icd clinfo
      libhdf5-dev hdf5-tools libcmocka-dev libyaml-dev
      python3 python3-numpy python3-matplotlib python3-h5py python3-yaml
      clang libclang-rt-14-dev valgrind)   # hardening: libFuzzer + sanitizer runtimes, memcheck
missing=()
for p in "${pkgs[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -eq 0 ]; then
  echo "install-deps: all ${#pkgs[@]} packages already installed"
  exit 0
fi
SUDO=""
[ "$(id -u)" -eq 0 ] || SUDO=sudo
echo "install-deps: installing ${missing[*]}"
$SUDO apt-get update
DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y --no-install-recommends "${missing[@]}"
