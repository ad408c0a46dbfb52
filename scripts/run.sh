#!/usr/bin/env bash
# The README quick start: `scripts/run.sh verify` or `scripts/run.sh test` on a fresh Debian 12.
#   verify: set up, build the ppfxt command only, run `ppfxt verify`; the report lands in report/.
#   test:   set up, build the suites, run the whole GoogleTest suite through ctest.
set -euo pipefail
cd "$(dirname "$0")/.."
what="${1:-}"
case "$what" in
  verify)
    bash scripts/setup.sh verify
    exec build/bin/ppfxt verify --out report ;;
  test)
    bash scripts/setup.sh test
    exec ctest --preset default ;;
  *)
    echo "usage: scripts/run.sh {verify|test}" >&2
    exit 2 ;;
esac
