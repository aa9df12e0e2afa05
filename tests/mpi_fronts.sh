#!/bin/sh
# The MPI evaluation backend gives the same front for 1, 2 and 3 ranks with the same seed
# (the acceptance check). Usage: mpi_fronts.sh TRUCKOPT STUDY
set -eu
exe=$1
study=$2
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
# mpirun refuses root unless told; CI machines often run as root. --oversubscribe lets
# three ranks share two cores.
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
# Under the sanitizer build: Open MPI leaks its own plugin allocations at MPI_Finalize
# (ompi_op_base_op_select, dlopen'ed components), which LeakSanitizer would report; the
# address and undefined-behaviour checks stay on.
export ASAN_OPTIONS="${ASAN_OPTIONS:-}:detect_leaks=0"
for n in 1 2 3; do
  mpirun --oversubscribe -np "$n" "$exe" pareto "$study" --out "$out/np$n" --no-figures
  grep -q "\"mpi_ranks\": $n" "$out/np$n/summary.json"
done
for n in 2 3; do
  cmp "$out/np1/front.csv" "$out/np$n/front.csv"
  cmp "$out/np1/generations.csv" "$out/np$n/generations.csv"
done
echo "identical fronts for 1, 2 and 3 ranks"
