#!/usr/bin/env bash
# Regenerates results/pareto: the front of critical speed against wear work for the radial
# truck's design space (results/pareto/study.yaml), then the knee, the two extremes and the
# conventional truck each through the curve entry and the stability analysis, so that the
# README can say what each looks like. Run from the repository root after building (about
# three minutes on two cores). With MPI: TRUCKOPT_LAUNCH="mpirun -np 2" and threads=1.
set -euo pipefail
cd "$(dirname "$0")/.."
exe=${TRUCKOPT_EXE:-./build/bin/truckopt}
out=results/pareto
. scripts/study_lib.sh
fresh front ${TRUCKOPT_LAUNCH:-} "$exe" pareto "$out/study.yaml"
rm -f "$out/front/evaluations.db"  # 1,600 rows; the front reruns from study.yaml
for design in knee best_critical_speed best_wear_work; do
  fresh "curve-$design" "$exe" simulate "$out/front/$design.yaml"
  fresh "stability-$design" "$exe" stability "$out/front/$design.yaml"
done
fresh curve-conventional "$exe" simulate
fresh stability-conventional "$exe" stability
rm -f "$out"/*/timeseries.csv  # large; regenerate with the simulate commands above
