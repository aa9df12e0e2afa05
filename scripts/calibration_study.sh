#!/usr/bin/env bash
# Regenerates results/calibration: synthetic traces of the Coulomb truck's curve entry
# with 2 % noise, then the fit of its four friction breakouts from 50 % off (study.yaml).
# Run from the repository root after building (about two minutes).
set -euo pipefail
cd "$(dirname "$0")/.."
exe=${TRUCKOPT_EXE:-./build/bin/truckopt}
out=results/calibration
. scripts/study_lib.sh
# The catalog's elastic contact (results/calibration/study.yaml says why).
fresh synthetic "$exe" synth design/catalog/coulomb.yaml \
  --channels ws1_aoa,ws1_lateral,truck1_warp,truck1_yaw,carbody_roll --noise 0.02 --seed "${SEED:-1}"
fresh fit "$exe" calibrate "$out/study.yaml"

# Coverage: the same fit on traces with other noise seeds. Each determined parameter's 95 %
# interval should hold the truth in about 95 % of them.
cov=$(mktemp -d)
trap 'rm -rf "$cov"' EXIT
echo "seed,parameter,truth,fitted,lower95,upper95,truth_inside" > "$out/coverage.csv.part"
run_seed() {
  "$exe" synth design/catalog/coulomb.yaml --channels ws1_aoa,ws1_lateral,truck1_warp,truck1_yaw,carbody_roll \
    --noise 0.02 --seed "$1" --out "$cov/$1/synthetic" > /dev/null
  cp "$out/study.yaml" "$cov/$1/study.yaml"
  "$exe" calibrate "$cov/$1/study.yaml" --out "$cov/$1/fit" --no-figures > /dev/null 2>&1
}
for seed in 1 2 3 4 5 6 7 8; do
  run_seed "$seed" &
  [ $((seed % 2)) -eq 0 ] && wait
done
wait
for seed in 1 2 3 4 5 6 7 8; do
  jq -r --arg s "$seed" '.parameters[] | [$s, .name, .truth, .fitted, (.interval95[0] // ""), (.interval95[1] // ""),
      (if .determined then .truth_inside_interval95 else "undetermined" end)] | @csv' "$cov/$seed/fit/fit.json" \
    | tr -d '"' >> "$out/coverage.csv.part"
done
mv "$out/coverage.csv.part" "$out/coverage.csv"
