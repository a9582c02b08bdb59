#!/usr/bin/env bash
# The same sweep locally and under `mpirun -n 2`: identical stored results, cases run on both
# ranks. Usage: mpi_sweep_test.sh ERYTHRO MPIEXEC   (registered with ctest when MPI is found)
set -euo pipefail
erythro=$1
mpiexec=$2
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT
for where in local mpi; do
  mkdir -p "$dir/$where"
  cat > "$dir/$where/study.toml" <<'TOML'
[study]
name = "mpi-check"
scenario = "rest"
keep_outputs = false
[fixed]
preset = "T4.1-2D"
[vary]
n = [40, 48, 56, 64]
"scale.k_b" = [0.5, 1, 2]
TOML
done
"$erythro" sweep "$dir/local/study.toml" --jobs 2 --quiet > "$dir/local.json"
# Root (CI) needs OpenMPI's consent; ASan builds: OpenMPI's own allocations are not ours to check.
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
export ASAN_OPTIONS=${ASAN_OPTIONS:-}${ASAN_OPTIONS:+:}detect_leaks=0
"$mpiexec" -n 2 --oversubscribe "$erythro" sweep "$dir/mpi/study.toml" --jobs 1 --quiet > "$dir/mpi.json"
grep -q '"ranks": 2' "$dir/mpi.json" || { echo "FAIL: the MPI sweep did not run on 2 ranks:"; cat "$dir/mpi.json"; exit 1; }
grep -q '"mpi": true' "$dir/mpi.json" || { echo "FAIL: the sweep under mpirun did not use MPI"; exit 1; }
"$erythro" results "$dir/mpi/study.toml" --csv "$dir/mpi.csv"
for rank in "rank 0" "rank 1"; do
  grep -q ",$rank," "$dir/mpi.csv" || { echo "FAIL: no case ran on $rank:"; cat "$dir/mpi.csv"; exit 1; }
done
local_digest=$("$erythro" results "$dir/local/study.toml" --digest)
mpi_digest=$("$erythro" results "$dir/mpi/study.toml" --digest)
cases=$(grep -c ',ok,' "$dir/mpi.csv")
echo "local digest $local_digest, MPI (2 ranks) digest $mpi_digest, $cases cases ok"
[[ $cases == 12 ]] || { echo "FAIL: expected 12 ok cases"; exit 1; }
[[ $local_digest == "$mpi_digest" ]] || { echo "FAIL: the stored results differ"; exit 1; }
echo PASS
