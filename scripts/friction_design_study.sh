#!/usr/bin/env bash
# Regenerates results/friction-design: the radial truck with friction elements
# (design/catalog/radial_friction.yaml) optimised over its interaxle and primary
# stiffnesses and its four friction breakouts on three curves (optimize.yaml), the
# front of critical speed against wear work over the same space (pareto.yaml), and each
# breakout halved and doubled at the optimum, one at a time (sensitivity.csv: which
# breakouts matter). Run from the repository root after building (about a minute on
# two cores).
set -euo pipefail
cd "$(dirname "$0")/.."
exe=${TRUCKOPT_EXE:-./build/bin/truckopt}
out=results/friction-design
. scripts/study_lib.sh
fresh optimize "$exe" optimize "$out/optimize.yaml"
fresh front "$exe" pareto "$out/pareto.yaml"
fresh stability-optimised "$exe" stability "$out/optimize/best.yaml" --speeds 5:90:18 --method both --no-figures
# One breakout at a time, at half and twice its optimum, on the three curves.
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
best="$out/optimize/best.yaml"
value() { grep -E "^    $1:" "$best" | awk '{print $2}'; }
curves=("2.5 150 6" "4 240 7.5" "5 300 8.5")
row() {  # label, then --set overrides of the car
  local label=$1; shift
  local line="$label"
  for c in "${curves[@]}"; do
    read -r deg spiral dur <<<"$c"
    "$exe" simulate "$best" "$@" --set track.degree_of_curve="$deg deg" --set track.spiral_length="$spiral ft" \
      --set run.duration="$dur s" --no-figures --out "$tmp/run" >/dev/null 2>&1 || true
    line+=$(python3 -c "
import json; d = json.load(open('$tmp/run/summary.json'))
print(',%s,%.1f,%.1f,%.3f' % (d['status'].split(' at ')[0], d['total_wear_work_J'], d['peak_flange_force_N'],
      min(w['min_wheel_load_ratio'] for w in d['wheelsets'])))")
    rm -rf "$tmp/run"
  done
  echo "$line"
}
{
  echo "variant,2.5deg_status,2.5deg_wear_work_J,2.5deg_peak_flange_force_N,2.5deg_min_wheel_load_ratio,4deg_status,4deg_wear_work_J,4deg_peak_flange_force_N,4deg_min_wheel_load_ratio,5deg_status,5deg_wear_work_J,5deg_peak_flange_force_N,5deg_min_wheel_load_ratio"
  row optimum
  for key in lateral_breakout vertical_breakout warp_breakout centreplate_breakout; do
    v=$(value $key)
    for f in 0.5 2; do
      row "${key}_x$f" --set vehicle.secondary.$key="$(python3 -c "print($v * $f)")"
    done
  done
} > "$tmp/sensitivity.csv"
mv "$tmp/sensitivity.csv" "$out/sensitivity.csv"
rm -f "$out"/*/timeseries.csv
