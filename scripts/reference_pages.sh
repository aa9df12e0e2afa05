#!/usr/bin/env bash
# Writes docs/reference/NAME.md for every input format from the tables the readers walk
# (`truckopt reference NAME`, design/input/reference_pages.hpp). A test checks the committed
# pages equal what the binary prints, so run this after changing a key. Run from the
# repository root after building.
set -euo pipefail
cd "$(dirname "$0")/.."
exe=${TRUCKOPT_EXE:-./build/bin/truckopt}
mkdir -p docs/reference
for page in case study sweep calibration files; do
  "$exe" reference "$page" > "docs/reference/$page.md.part"
  mv "docs/reference/$page.md.part" "docs/reference/$page.md"
done
