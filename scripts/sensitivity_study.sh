#!/usr/bin/env bash
# Regenerates results/sensitivity: the radial truck's design space screened by Morris and
# measured by Sobol's indices (about a minute on two cores). Run from the repository root
# after building.
set -euo pipefail
cd "$(dirname "$0")/.."
exe=${TRUCKOPT_EXE:-./build/bin/truckopt}
out=results/sensitivity
. scripts/study_lib.sh
fresh morris "$exe" sensitivity "$out/study.yaml" --set sensitivity.method=morris
fresh sobol "$exe" sensitivity "$out/study.yaml" --set sensitivity.method=sobol
