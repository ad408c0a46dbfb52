#!/usr/bin/env bash
# CI: ppfxt-mpi (app/mpi_main.cpp) with 2 ranks against the single-process run: builds ppfxt and
# ppfxt-mpi in the default build and runs the ctest labelled mpi
# (tests/app/mpi_equals_single_run.sh: verify on sampled claims, a short montecarlo campaign).
# As root Open MPI needs --allow-run-as-root; --oversubscribe lets 2 ranks share fewer cores.
set -euo pipefail
cd "$(dirname "$0")/.."
cmake --preset default >/dev/null
cmake --build build -j2 --target ppfxt ppfxt-mpi
ctest --test-dir build -L mpi --output-on-failure
