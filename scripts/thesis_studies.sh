#!/usr/bin/env bash
# Regenerates results/thesis: the parametric studies of the thesis's Chapter 3, one
# `truckopt study` of design/studies/NAME.yaml into results/thesis/NAME each (about a
# minute on two cores). Run from the repository root after building.
set -euo pipefail
cd "$(dirname "$0")/.."
exe=${TRUCKOPT_EXE:-./build/bin/truckopt}
out=results/thesis
. scripts/study_lib.sh
mkdir -p "$out"
for study in baseline-curve-entry spiral-length degree-of-curve rail-flexibility \
             wheel-rail-profile interconnection coulomb-friction; do
  # A point that leaves the contact table ends the command with 1 (fresh keeps it): its
  # row in points.csv says so.
  fresh "$study" "$exe" study "design/studies/$study.yaml"
done
# A screenshot of the baseline study's report page, for the README (needs chromium).
if command -v chromium > /dev/null; then
  chromium --headless --no-sandbox --disable-gpu --hide-scrollbars --window-size=1200,1800 \
    --screenshot="$out/report-screenshot.png" \
    "file://$PWD/$out/baseline-curve-entry/report.html" > /dev/null 2>&1
fi
