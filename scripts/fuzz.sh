#!/usr/bin/env bash
# Builds the libFuzzer harnesses (clang, ASan + UBSan; the fuzz preset) and runs each for
# FUZZ_SECONDS (default 60) from seeds in the repository: the catalog, the studies, the
# malformed corpus and fuzz/seeds/ (synthetic wheel/rail pairs; the measured profiles of
# ../shared, trimmed, are added when present: they may not be copied into the repository).
# Fails on any crash, hang (a unit over 10 s), leak or sanitizer report; the finding is left
# in build-fuzz/findings/. Run from the repository root.
set -euo pipefail
cd "$(dirname "$0")/.."
seconds=${FUZZ_SECONDS:-60}
cmake --preset fuzz > /dev/null
cmake --build --preset fuzz --target fuzz_case_yaml fuzz_contact fuzz_profile fuzz_study fuzz_trace
mkdir -p build-fuzz/findings
run() {  # harness, seed files...
  local name=$1
  shift
  local corpus=build-fuzz/corpus/$name
  mkdir -p "$corpus"
  cp "$@" "$corpus/"
  echo "== fuzz_$name for $seconds s" >&2
  ./build-fuzz/bin/fuzz_"$name" "$corpus" -max_total_time="$seconds" -timeout=10 -rss_limit_mb=4096 \
    -artifact_prefix=build-fuzz/findings/"$name"- -print_final_stats=1 2>&1 | tail -n 12
  [ "${PIPESTATUS[0]}" -eq 0 ]
}
# Wheel/rail pairs from the measured profiles, every third point (small inputs fuzz faster).
pairs=build-fuzz/seeds/contact
mkdir -p "$pairs"
shared=../shared/data/profiles
trim() { awk '/point.begin/{p=1; print; next} /point.end/{p=0} p{if (n++ % 3) next} {print}' "$1"; }
if [ -d "$shared" ]; then
  for wheel in "$shared"/*.prw; do
    for rail in "$shared"/*.prr; do
      { trim "$wheel"; echo "%%"; trim "$rail"; } > "$pairs/$(basename "$wheel" .prw)-on-$(basename "$rail" .prr)"
    done
  done
fi
seeds() {  # the harness, then its seed files
  case $1 in
    case_yaml) echo case_yaml design/catalog/*.yaml tests/data/bad/case-*.yaml ;;
    contact) echo contact fuzz/seeds/contact/* $(find "$pairs" -type f) ;;
    study) echo study design/studies/*.yaml tests/data/pareto_small.yaml tests/data/bad/optimize-*.yaml \
      tests/data/bad/pareto-*.yaml tests/data/bad/study-*.yaml ;;
    trace) echo trace tests/data/bad/trace-*.csv ;;
    profile) echo profile tests/data/bad/profile-*.prw ;;
  esac
}
# Two harnesses at a time, one a core: each still runs its FUZZ_SECONDS, in half the wall
# time (CI's whole run must stay under 30 minutes on two cores).
together() {
  local name pids=() rc=0
  for name in "$@"; do
    # shellcheck disable=SC2046  # seed names are plain paths
    run $(seeds "$name") > "build-fuzz/$name.log" 2>&1 &
    pids+=($!)
  done
  for name in "$@"; do
    wait "${pids[0]}" || rc=1
    pids=("${pids[@]:1}")
    cat "build-fuzz/$name.log" >&2
  done
  return $rc
}
together contact study  # the slowest first: every input builds contact tables
together case_yaml trace
together profile
echo "fuzzers: nothing found in $seconds s each" >&2
