#!/usr/bin/env bash
# Regenerates results/radial-truck: the optimised radial truck against the conventional
# baseline truck on the study's curves, and both critical speeds. Run from the repository
# root after building (about two minutes on two cores).
set -euo pipefail
cd "$(dirname "$0")/.."
exe=${TRUCKOPT_EXE:-./build/bin/truckopt}
out=results/radial-truck
. scripts/study_lib.sh
fresh optimize "$exe" optimize "$out/study.yaml"
for deg in 2.5 5; do
  fresh "conventional-$deg-deg" "$exe" simulate --set track.degree_of_curve="$deg deg"
  fresh "optimised-$deg-deg" "$exe" simulate "$out/optimize/best.yaml" --set track.degree_of_curve="$deg deg"
done
fresh stability-conventional "$exe" stability
fresh stability-optimised "$exe" stability "$out/optimize/best.yaml"
rm -f "$out"/*/timeseries.csv  # large; regenerate with the simulate commands above
