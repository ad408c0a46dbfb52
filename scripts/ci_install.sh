#!/usr/bin/env bash
# CI: ppfxt as an installed library. Run after the default build (scripts/run.sh test), from
# any folder; exits non-zero on the first failure.
#   1. cmake --install of the default build into a temporary prefix; the installed ppfxt runs
#      and its codegen writes the installed ppfxt_eta.h byte for byte;
#   2. every installed header compiles from the prefix alone (C header as C99 -pedantic and as
#      C++; C++ headers with -std=c++20), no path into the source or build tree;
#   3. examples/c (find_package and pkg-config: the same output) and examples/cpp built against
#      the prefix, run, their output checked;
#   4. the MEX source of `ppfxt codegen --lang mex` built with GNU Octave's mkoctfile --mex
#      (Debian liboctave-dev, installed here: Octave is for CI only) and called from
#      examples/mex/check_eta_mex.m, which checks its values and codes against the C example
#      and `ppfxt eta --json` (bit for bit), a point outside the funnel, an invalid parameter
#      and malformed calls;
#   5. the MEX source of `ppfxt codegen --lang mex --model models/exp_ubf29.toml`, built the
#      same way and checked by examples/mex/check_model_mex.m against the built-in kernel's
#      MEX (codes equal, values within 4 ulp), with its vector form and malformed calls.
set -euo pipefail
cd "$(dirname "$0")/.."
root=$(pwd)
build=$root/build
start=$SECONDS
step() { printf '\n== ci_install: %s (%d s)\n' "$1" $((SECONDS - start)); }
fail() {
  echo "ci_install: FAIL: $*" >&2
  exit 1
}

step "build what the install needs"
[ -f "$build/CMakeCache.txt" ] || cmake --preset default
cmake --build "$build" -j2 --target ppfxt ppfxt_control ppfxt_engine

work=$(mktemp -d "${TMPDIR:-/tmp}/ppfxt_ci_install.XXXXXX")
trap 'rm -rf "$work"' EXIT
prefix=$work/prefix

step "cmake --install into $prefix"
cmake --install "$build" --prefix "$prefix" >"$work/install.log"
inc=$prefix/include/ppfxt
for f in bin/ppfxt include/ppfxt/ppfxt_eta.h include/ppfxt/ppfxt/generated/eta_kernels.hpp \
  include/ppfxt/lemmas/performance_function.hpp include/ppfxt/numeric/control/controller.hpp \
  lib/libppfxt_control.a lib/libppfxt_engine.a include/ppfxt/numeric/engine/sampler.hpp \
  lib/cmake/ppfxt/ppfxtConfig.cmake lib/cmake/ppfxt/ppfxtTargets.cmake \
  share/pkgconfig/ppfxt_eta.pc share/ppfxt/scenarios/sim1.toml; do
  [ -e "$prefix/$f" ] || fail "not installed: $f"
done
"$prefix/bin/ppfxt" --version
"$prefix/bin/ppfxt" codegen --out "$work/codegen" >/dev/null
cmp "$work/codegen/ppfxt_eta.h" "$inc/ppfxt_eta.h" ||
  fail "the installed ppfxt_eta.h is not what the installed ppfxt codegen writes"

step "every installed header compiles from the prefix alone"
# From an empty folder, with only the prefix's include folder: the source tree is not seen.
mkdir "$work/headers" && cd "$work/headers"
cc -std=c99 -pedantic -Wall -Wextra -Werror -fsyntax-only -I "$inc" -x c - <<<'#include <ppfxt_eta.h>'
# Each header (ppfxt_eta.h also as C++) alone, included twice (include guards), two at a time:
# the lemmas pull Boost.Multiprecision, a few seconds each.
cat >check_one.sh <<'EOF'
f=$(mktemp --suffix=.cpp ./hXXXXXX)
printf '#include <%s>\n#include <%s>\n' "$2" "$2" >"$f"
c++ -std=c++20 -Wall -Wextra -Werror -fsyntax-only -I "$1" "$f" ||
  { echo "ci_install: FAIL: $2 does not compile from the prefix alone" >&2; exit 255; }
EOF
(cd "$inc" && find . -name '*.hpp' -o -name '*.h') | sed 's|^\./||' | sort >headers.txt
xargs -P 2 -n 1 sh check_one.sh "$inc" <headers.txt
echo "$(wc -l <headers.txt) headers compile from the prefix alone"
cd "$root"

step "examples/c against the prefix (find_package and pkg-config)"
cmake -S examples/c -B "$work/c" -DCMAKE_PREFIX_PATH="$prefix" >/dev/null
cmake --build "$work/c" >/dev/null
"$work/c/eta_example" | tee "$work/c_example.txt"
PKG_CONFIG_PATH=$prefix/share/pkgconfig cmake -S examples/c -B "$work/c-pc" -DUSE_PKG_CONFIG=ON \
  >/dev/null
cmake --build "$work/c-pc" >/dev/null
"$work/c-pc/eta_example" >"$work/c_example_pc.txt"
cmp "$work/c_example.txt" "$work/c_example_pc.txt" || fail "pkg-config build prints otherwise"
# The point (0.6, -0.05) inside, (0.6, 0) outside, t = -1 invalid, Ts = 0 named.
grep -q '^0.59999999999999998 -0.050000000000000003 0 ' "$work/c_example.txt" || fail "c: inside"
grep -q '^0.59999999999999998 0 1 NaN NaN NaN$' "$work/c_example.txt" || fail "c: outside"
grep -q '^-1 0 2 NaN NaN NaN$' "$work/c_example.txt" || fail "c: t < 0"
grep -q '^invalid Ts 2 Ts$' "$work/c_example.txt" || fail "c: Ts = 0"

step "examples/cpp against the prefix"
cmake -S examples/cpp -B "$work/cpp" -DCMAKE_PREFIX_PATH="$prefix" >/dev/null
cmake --build "$work/cpp" -j2 >/dev/null
"$work/cpp/controller_example" "$prefix/share/ppfxt/scenarios/sim1.toml" | tee "$work/cpp.txt"
grep -q '^step t = 0: status 0, ' "$work/cpp.txt" || fail "cpp: the step at t = 0"
grep -q 'completed yes, funnel exit none' "$work/cpp.txt" || fail "cpp: the run"

step "the MEX source under GNU Octave"
if ! command -v mkoctfile >/dev/null || ! command -v octave-cli >/dev/null; then
  export DEBIAN_FRONTEND=noninteractive
  apt-get update -qq
  apt-get install -y -qq --no-install-recommends liboctave-dev >/dev/null
fi
"$prefix/bin/ppfxt" codegen --lang mex --out "$work/mex"
cmp "$work/mex/ppfxt_eta.h" "$inc/ppfxt_eta.h" || fail "the MEX's ppfxt_eta.h is not the installed one"
(cd "$work/mex" && CFLAGS="-std=c99 -O2 -Wall -Wextra -Werror" mkoctfile --mex ppfxt_eta_mex.c)
octave-cli --norc --no-history --quiet examples/mex/check_eta_mex.m "$work/mex" \
  "$work/c_example.txt" "$prefix/bin/ppfxt"

step "a model's MEX source under GNU Octave"
"$prefix/bin/ppfxt" codegen --lang mex --model models/exp_ubf29.toml --out "$work/model_mex"
(cd "$work/model_mex" &&
  CFLAGS="-std=c99 -O2 -Wall -Wextra -Werror" mkoctfile --mex ppfxt_eta_model_exp_ubf29_mex.c)
octave-cli --norc --no-history --quiet examples/mex/check_model_mex.m "$work/model_mex" "$work/mex"

step "done"
