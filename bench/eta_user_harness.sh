#!/usr/bin/env bash
# The generated ppfxt_eta.h against the SymPy peer, compiled exactly as a user compiles a program
# that includes it: `cc -O2 eta_user_harness.c -lm`, no other flag (bench/eta_user_harness.c).
# Writes ppfxt_eta.h with ppfxt-codegen and the C peer with bench/sympy_peer.py --c into a
# scratch directory, then builds and runs the harness twice: with the header's default (the
# vector path where it finds libmvec) and with the opt-out -DPPFXT_ETA_SIMD=0 (the scalar loop).
#   bash bench/eta_user_harness.sh [BUILD_DIR] [POINTS]   (default build, 4096 points)
# Needs a built ppfxt-codegen (BUILD_DIR/bin/ppfxt-codegen), python3 with sympy, and cc.
set -euo pipefail
here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
build=${1:-$here/../build}
points=${2:-4096}
codegen=$build/bin/ppfxt-codegen
if [[ ! -x $codegen ]]; then
  echo "eta_user_harness.sh: no ppfxt-codegen at $codegen (build the target ppfxt-codegen)" >&2
  exit 2
fi
if [[ ! $points =~ ^[1-9][0-9]*$ ]]; then
  echo "eta_user_harness.sh: POINTS must be a positive integer, not '$points'" >&2
  exit 2
fi
cc=${CC:-cc}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
"$codegen" "$work/eta_kernels.hpp" "$work/ppfxt_eta.h" "$work/naive.hpp"
python3 "$here/sympy_peer.py" --c "$work/sympy_peer.h"
"$cc" -O2 -I"$work" "$here/eta_user_harness.c" -o "$work/harness" -lm
"$cc" -O2 -DPPFXT_ETA_SIMD=0 -I"$work" "$here/eta_user_harness.c" -o "$work/harness_scalar" -lm
echo "## $cc -O2 eta_user_harness.c -lm ($("$cc" --version | head -n1)); $(uptime | sed 's/.*load/load/')"
"$work/harness" "$points"
echo "## $cc -O2 -DPPFXT_ETA_SIMD=0 eta_user_harness.c -lm (the opt-out: the scalar loop)"
"$work/harness_scalar" "$points"
