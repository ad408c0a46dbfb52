#!/usr/bin/env bash
# Runs the libFuzzer targets of fuzz/ (clang-14, AddressSanitizer + UBSan; built in build-asan/
# by the asan preset):
#   scripts/fuzz.sh [SECONDS] [TARGET...]
# SECONDS per target (default 60); TARGET among parse_number, cli, scenario, eta_kernels, model
# (default all five). Each run starts from the committed corpus fuzz/corpus/<target>/ and writes the new
# inputs it finds to build-asan/fuzz-corpus/<target>/ (the committed corpus stays as it is). A
# finding (crash, sanitizer report, broken contract, timeout) leaves
# build-asan/fuzz-artifacts/<target>/{crash,timeout,oom}-* and makes the script exit non-zero;
# reproduce it with build-asan/bin/ppfxt_fuzz_<target> <that file>, then turn it into a
# regression test. Longer runs: scripts/fuzz.sh 3600 (an hour each), FUZZ_JOBS=2 for two
# processes per target, FUZZ_SEED=N for a fixed libFuzzer seed (CI uses 1).
set -euo pipefail
cd "$(dirname "$0")/.."
secs="${1:-60}"
[ $# -gt 0 ] && shift
targets=("$@")
[ ${#targets[@]} -gt 0 ] || targets=(parse_number cli scenario eta_kernels model)
[ -f build-asan/CMakeCache.txt ] || cmake --preset asan
build=()
for t in "${targets[@]}"; do build+=("ppfxt_fuzz_$t"); done
cmake --build --preset asan --target "${build[@]}"
export ASAN_OPTIONS="${ASAN_OPTIONS:-detect_leaks=1:abort_on_error=1}"
export LSAN_OPTIONS="${LSAN_OPTIONS:-suppressions=$PWD/cmake/lsan.supp}"
export UBSAN_OPTIONS="${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}"
status=0
for t in "${targets[@]}"; do
  mkdir -p "build-asan/fuzz-corpus/$t" "build-asan/fuzz-artifacts/$t"
  echo "fuzz: $t, ${secs} s from fuzz/corpus/$t"
  args=(-max_total_time="$secs" -timeout=20 -rss_limit_mb=4096 -print_final_stats=1
        -artifact_prefix="build-asan/fuzz-artifacts/$t/")
  [ -n "${FUZZ_SEED:-}" ] && args+=(-seed="$FUZZ_SEED")
  [ -n "${FUZZ_JOBS:-}" ] && args+=(-jobs="$FUZZ_JOBS" -workers="$FUZZ_JOBS")
  if ! "build-asan/bin/ppfxt_fuzz_$t" "${args[@]}" "build-asan/fuzz-corpus/$t" "fuzz/corpus/$t"; then
    echo "fuzz: $t found a problem: build-asan/fuzz-artifacts/$t/" >&2
    status=1
  fi
done
exit "$status"
