#!/usr/bin/env bash
# The whole test suite under AddressSanitizer + UndefinedBehaviorSanitizer (the sanitize
# preset, build-sanitize/): any report fails the test that caused it. Run from the
# repository root (about 20 minutes on two cores, most of it the build).
set -euo pipefail
cd "$(dirname "$0")/.."
cmake --preset sanitize > /dev/null
cmake --build --preset sanitize
ctest --preset sanitize -j2
