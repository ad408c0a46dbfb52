#!/usr/bin/env bash
# ppfxt-mpi with 2 ranks (and 1) gives the single run's report (timings aside), for verify on
# sampled and whole claims (montecarlo: mpi_shard_montecarlo_bytes.sh).
# Usage: mpi_equals_single_run.sh PPFXT PPFXT_MPI MPIEXEC SOURCE_DIR
set -euo pipefail
ppfxt=$1 ppfxt_mpi=$2 mpiexec=$3 src=$4
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cd "$work"
mpirun=("$mpiexec" --allow-run-as-root --oversubscribe -np 2)

# The reports without their timings: "seconds" of each claim, the run's "wall_seconds", and the
# Markdown lines that print them.
untimed() {
  python3 - "$1" <<'PY'
import json, sys
j = json.load(open(sys.argv[1]))
j["run"].pop("wall_seconds", None)
for c in j["claims"]:
    c.pop("seconds", None)
print(json.dumps(j, sort_keys=True, indent=1))
PY
}
untimed_md() { grep -v -e '^| wall time' -e '^Verdict \*\*' "$1"; }

claims='lemma1.*'
"$ppfxt" verify --only "$claims" --samples 3000 --seed 7 --out single >/dev/null
"${mpirun[@]}" "$ppfxt_mpi" verify --only "$claims" --samples 3000 --seed 7 --threads 1 \
  --out mpi >/dev/null
diff <(untimed single/verification.json) <(untimed mpi/verification.json)
diff <(untimed_md single/verification.md) <(untimed_md mpi/verification.md)
diff <(cd single && find . -type f | sort) <(cd mpi && find . -type f | sort)
# One rank: its own shard 0/1, merged as any other.
"$mpiexec" --allow-run-as-root -np 1 "$ppfxt_mpi" verify --only "$claims" --samples 3000 \
  --seed 7 --out mpi1 >/dev/null
diff <(untimed single/verification.json) <(untimed mpi1/verification.json)

echo "ppfxt-mpi -np 2 and -np 1 equal the single run (verify --only '$claims')"
