#!/usr/bin/env bash
# The sanitizer part of CI (.ci/run, after `bash scripts/run.sh test`, which installed the
# packages): the asan preset (clang-14, AddressSanitizer + UndefinedBehaviorSanitizer,
# build-asan/) of the symbolic, lemmas and app suites and the fuzzers, a chosen subset of the
# tests under the sanitizers, and a short libFuzzer run of every fuzz/ target from its corpus.
# PPFXT_ASAN_TESTS overrides the test selection, PPFXT_FUZZ_SECONDS the fuzzing time per target.
set -euo pipefail
cd "$(dirname "$0")/.."
# ctest names are Suite.Test; PPFXT_ASAN_TESTS overrides the selection.
ASAN_TESTS='^(GeneratedKernelDomain|CodegenOutput|Printer|Derivation)\.'
ASAN_TESTS+='|^(Lemma[0-9]|BarrierFunction|PerformanceFunction|PowerIntegral|Ratio|Remark1|SettlingParams)'
ASAN_TESTS+='|^(CmdEta|CmdCodegen|ParseNumber|DumpJson)\.'
start=$(date +%s)
cmake --preset asan
cmake --build --preset asan --target ppfxt_symbolic_tests ppfxt_lemmas_tests ppfxt_app_tests \
  ppfxt_fuzzers
built=$(date +%s)
ctest --preset asan -R "${PPFXT_ASAN_TESTS:-$ASAN_TESTS}"
tested=$(date +%s)
FUZZ_SEED=1 bash scripts/fuzz.sh "${PPFXT_FUZZ_SECONDS:-60}"
done_at=$(date +%s)
echo "ci: sanitizer build $((built - start)) s, tests $((tested - built)) s, fuzzing $((done_at - tested)) s"
