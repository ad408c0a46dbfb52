#!/usr/bin/env bash
# Installs the Debian 12 packages ppfxt needs (idempotent), then configures the default CMake
# preset and builds what the mode needs. Run as root on a fresh machine (or with sudo available).
#   scripts/setup.sh verify   the ppfxt command only (no tests, benchmarks or MPI)
#   scripts/setup.sh test     also the test suites, ppfxt-mpi and what the tests run (default)
#   scripts/setup.sh all      also the benchmarks
set -euo pipefail
cd "$(dirname "$0")/.."
mode="${1:-test}"
case "$mode" in
  verify | test | all) ;;
  *)
    echo "usage: scripts/setup.sh [verify|test|all]" >&2
    exit 2 ;;
esac

# What `ppfxt verify` needs to build and draw its figures.
PACKAGES=(
  build-essential cmake pkg-config git
  libginac-dev libcln-dev libeigen3-dev libboost-dev
  libcli11-dev libtomlplusplus-dev nlohmann-json3-dev libfmt-dev
  libflint-arb-dev libflint-dev libmpfr-dev libgmp-dev
  gnuplot-nox fonts-dejavu-core
)
# What the tests and benchmarks need besides.
TEST_PACKAGES=(
  libgtest-dev libgmock-dev libbenchmark-dev
  libopenmpi-dev openmpi-bin  # ppfxt-mpi (app/mpi_main.cpp) and its test
  # SLEEF (the vector math of the batch eta kernels) and SymPy (bench/sympy_peer.py).
  libsleef-dev python3-sympy
  # clang-14 with compiler-rt: the asan preset (AddressSanitizer + UBSan) and the libFuzzer
  # targets of fuzz/ that CI builds after the default build (.ci/run); always installed.
  clang-14 libclang-rt-14-dev
)

[ "$mode" = verify ] || PACKAGES+=("${TEST_PACKAGES[@]}")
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

# A verify build leaves the suites out; a later test build turns them back on in the same tree.
if [ "$mode" = verify ]; then
  cmake --preset default -DPPFXT_BUILD_TESTS=OFF -DPPFXT_BUILD_BENCH=OFF -DPPFXT_WITH_MPI=OFF
  cmake --build --preset default --target ppfxt
elif [ "$mode" = test ]; then
  cmake --preset default -DPPFXT_BUILD_TESTS=ON -DPPFXT_BUILD_BENCH=OFF -DPPFXT_WITH_MPI=ON
  cmake --build --preset default
else
  cmake --preset default -DPPFXT_BUILD_TESTS=ON -DPPFXT_BUILD_BENCH=ON -DPPFXT_WITH_MPI=ON
  cmake --build --preset default
fi
