#!/usr/bin/env bash
# Regenerates everything under results/ from the committed YAML, one study script after
# another (about 20 minutes on two cores).
# Run from the repository root after building; TRUCKOPT_EXE overrides the binary.
set -euo pipefail
cd "$(dirname "$0")/.."
for study in contact_geometry_study radial_truck_study pareto_study pareto_irregular_study regimes_study friction_design_study sensitivity_study calibration_study thesis_studies; do
  echo "== scripts/$study.sh" >&2
  bash "scripts/$study.sh"
done
