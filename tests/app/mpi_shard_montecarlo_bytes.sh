#!/usr/bin/env bash
# montecarlo divided across K ranks of ppfxt-mpi (K = 1, 2, 3 and more ranks than runs: the ranks
# beyond the runs hold none) and across K `--shard k/K` processes merged by `ppfxt merge`
# (K = 1, 2, 3) writes the single run's files byte for byte. A short Sim II campaign (horizon 1.5 s, 5 runs) keeps it
# within a few seconds per division.
# Usage: mpi_shard_montecarlo_bytes.sh PPFXT PPFXT_MPI MPIEXEC SOURCE_DIR
set -euo pipefail
ppfxt=$1 ppfxt_mpi=$2 mpiexec=$3 src=$4
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cd "$work"
runs=5
more=$((runs + 1))  # more ranks than runs: one of them holds no run

# Two folders hold the same files with the same bytes.
same_files() {
  diff <(cd "$1" && find . -type f | sort) <(cd "$2" && find . -type f | sort)
  (cd "$1" && find . -type f -print0) | while IFS= read -r -d '' f; do
    cmp "$1/$f" "$2/$f"
  done
}

sed 's/horizon = 20.0/horizon = 1.5/' "$src/scenarios/sim2.toml" > mc.toml
"$ppfxt" montecarlo mc.toml --runs "$runs" --seed 3 --out single >/dev/null

for np in 1 2 3 "$more"; do
  "$mpiexec" --allow-run-as-root --oversubscribe -np "$np" "$ppfxt_mpi" montecarlo mc.toml \
    --runs "$runs" --seed 3 --out "mpi$np" >/dev/null
  same_files single "mpi$np"
done

for n in 1 2 3; do
  dirs=()
  for ((k = 0; k < n; ++k)); do
    "$ppfxt" montecarlo mc.toml --runs "$runs" --seed 3 --shard "$k/$n" --out "shard$n/s$k" \
      >/dev/null
    dirs+=("shard$n/s$k")
  done
  "$ppfxt" merge "${dirs[@]}" --out "merged$n" >/dev/null
  same_files single "merged$n"
done
echo "montecarlo ($runs runs): ppfxt-mpi -np 1, 2, 3, $more and --shard k/1, k/2, k/3 + merge equal the single run byte for byte"
