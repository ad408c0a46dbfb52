#!/usr/bin/env bash
# Installs every Debian 12 package ppfxt needs (idempotent), then configures and builds with the
# default CMake preset. Run as root on a fresh machine (or with sudo available).
set -euo pipefail
cd "$(dirname "$0")/.."

PACKAGES=(
  build-essential cmake pkg-config git
  libginac-dev libcln-dev libeigen3-dev libboost-dev
  libgtest-dev libgmock-dev libbenchmark-dev
  libcli11-dev libtomlplusplus-dev nlohmann-json3-dev libfmt-dev
  libflint-arb-dev libflint-dev libmpfr-dev libgmp-dev
  gnuplot-nox fonts-dejavu-core
  libopenmpi-dev openmpi-bin  # ppfxt-mpi (app/mpi_main.cpp) and its test
  # SLEEF (the vector math of the batch eta kernels) and SymPy (bench/sympy_peer.py).
  libsleef-dev python3-sympy
  # clang-14 with compiler-rt: the asan preset (AddressSanitizer + UBSan) and the libFuzzer
  # targets of fuzz/ that CI builds after the default build (.ci/run); always installed.
  clang-14 libclang-rt-14-dev
)

missing=()
for pkg in "${PACKAGES[@]}"; do
  dpkg-query -W -f='${Status}' "$pkg" 2>/dev/null | grep -q "install ok installed" || missing+=("$pkg")
done
if ((${#missing[@]})); then
  echo "ppfxt setup: installing ${missing[*]}"
  SUDO=""
  [ "$(id -u)" -eq 0 ] || SUDO="sudo"
  $SUDO apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
fi

cmake --preset default
cmake --build --preset default
