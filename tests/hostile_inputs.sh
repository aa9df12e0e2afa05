#!/usr/bin/env bash
# Hostile inputs end to end (issue 16's acceptance check): each class of fault the issue
# names, tried through the real executable as a hostile user would, with the inputs made
# here in a temporary folder (none is committed). Every run is bounded: its memory by
# `ulimit -v`, its time by `timeout` (a hang is a failure). For each refused input:
#   - the exit code the issue gives: 2 for input errors, 1 for run failures;
#   - stderr is exactly one line, starting "truckopt: " and naming the file or option;
#   - no output folder is left behind (exit 2), no partial "*.part" file (exit 1);
#   - no C++ internals reach the user ('terminate', 'Segmentation', 'std::', ...).
# The valid runs of the "baseline" category show the fixtures and the limits are sound.
# Prints a table (category, case, PASS/FAIL, reason); exits 1 if any case fails.
#
# Usage: hostile_inputs.sh TRUCKOPT [PROFILES_DIR]
#   PROFILES_DIR: the shared wheel and rail profiles (default ../shared/data/profiles
#   beside the repository). Environment: HOSTILE_VMEM_KB (memory limit, KiB),
#   HOSTILE_TIMEOUT (seconds a command may take), HOSTILE_KEEP=1 (keep the temp folder),
#   HOSTILE_VERBOSE=1 (the message of every case, passed or not).
set -u
exe=$(realpath "$1")
here=$(cd "$(dirname "$0")" && pwd)
profiles=$(realpath "${2:-$here/../../shared/data/profiles}")

# The valid runs below need about 130 MiB of address space (gnuplot drawing the figures;
# truckopt alone stays under 100 MiB): 512 MiB leaves a margin of four while still
# catching a short input that makes the tool allocate without bound.
vmem_kb=${HOSTILE_VMEM_KB:-524288}
time_limit=${HOSTILE_TIMEOUT:-60}
# AddressSanitizer reserves terabytes of address space: under it the limit cannot apply.
if grep -qa __asan_init "$exe"; then vmem_kb=unlimited; fi

w=$(mktemp -d)                 # generated inputs
outs=$w/out                    # every run's --out folder, one per case
cwd=$w/cwd                     # the working directory of every run: must stay empty
logs=$w/logs
mkdir -p "$outs" "$cwd" "$logs" "$w/profiles"
bg_pid=0
cleanup() {
  [ "$bg_pid" -eq 0 ] || kill "$bg_pid" 2>/dev/null
  if [ "${HOSTILE_KEEP:-0}" = 1 ]; then echo "kept $w"; else rm -rf "$w"; fi
}
trap cleanup EXIT
trap 'exit 130' INT TERM

# ---------------------------------------------------------------------------------------
# Running one command and recording its outcome
# ---------------------------------------------------------------------------------------
results=()    # "category<TAB>case<TAB>PASS|FAIL<TAB>seconds<TAB>reason"
n=0           # the case number: names its out folder and its logs
rc=0 out='' err='' stdout='' t0=0

# begin_case: the next case's number, out folder and start time.
begin_case() { n=$((n + 1)); out=$outs/case-$n; t0=$EPOCHREALTIME; }

# run_tool ARGS...: the executable under the memory and time limits, in $cwd; sets rc and
# the files $stdout, $err.
run_tool() {
  stdout=$logs/$n.out err=$logs/$n.err
  (cd "$cwd" && ulimit -v "$vmem_kb" && exec timeout -k 5 "$time_limit" "$exe" "$@") \
    > "$stdout" 2> "$err" < /dev/null
  rc=$?
}

# with_out CMD ARGS...: the command line with "--out $out" after the subcommand (none
# after a word that is not one).
with_out() {
  local cmd=$1; shift
  case $cmd in
    simulate|contact|stability|optimize|pareto|study|calibrate|synth) printf '%s\0' "$cmd" --out "$out" "$@" ;;
    *) printf '%s\0' "$cmd" "$@" ;;
  esac
}

fails=()      # the reasons the current case fails
fail() { fails+=("$1"); }

first_line() { local l; l=$(head -n 1 "$err" | LC_ALL=C tr -cd '[:print:]'); echo "${l:0:110}"; }

# check_exit EXPECTED: rc is one of EXPECTED ("2", "1|2", ...); a timeout is a hang, a
# code above 128 a signal (a crash).
check_exit() {
  case "|$1|" in *"|$rc|"*) return ;; esac
  if [ "$rc" -eq 124 ] || [ "$rc" -eq 137 ]; then
    fail "hang: no end within $time_limit s (expected exit $1)"
  elif [ "$rc" -gt 128 ]; then
    fail "killed by SIG$(kill -l $((rc - 128)) 2>/dev/null) (expected exit $1)"
  else
    fail "exit $rc, expected $1"
  fi
}

# check_one_line MENTION: stderr is one line "truckopt: ..." naming what MENTION asks:
# parts separated by '&' are all required, each a '|'-separated list of alternatives (a
# file's name, an option, a key): "case.yaml&run.duration|rk4_step".
check_one_line() {
  local line part alt named lines=() parts=() alts=()
  mapfile -t lines < <(tr -d '\0' < "$err")
  line=${lines[0]:-}
  [ ${#lines[@]} -eq 1 ] || fail "stderr has ${#lines[@]} lines, not one"
  [[ $line == "truckopt: "* ]] || fail "stderr does not start 'truckopt: '"
  IFS='&' read -r -a parts <<< "$1"
  for part in "${parts[@]}"; do
    named=0
    IFS='|' read -r -a alts <<< "$part"
    for alt in "${alts[@]}"; do [[ $line == *"$alt"* ]] && named=1; done
    [ "$named" -eq 1 ] || fail "message does not name '$part'"
  done
}

# check_no_folder: an input error leaves no output folder.
check_no_folder() {
  [ ! -e "$out" ] || fail "output folder left behind ($(ls -A "$out" | head -n 3 | tr '\n' ' '))"
}

# check_no_partial: a failed run leaves no half-written file.
check_no_partial() {
  [ ! -d "$out" ] || [ -z "$(find "$out" -name '*.part')" ] || fail "partial files left in the output folder"
}

# check_no_internals: no C++ text, crash or abort reaches the user.
internals=(terminate Segmentation 'std::' basic_string stod bad_alloc 'core dumped' Aborted)
check_no_internals() {
  local word found=()
  mapfile -t found < <(cat "$err" "$stdout" | tr -d '\0' | grep -aoF "${internals[@]/#/-e}" | sort -u)
  for word in "${found[@]}"; do fail "output contains '$word'"; done
}

# check_cwd_untouched: nothing written in the working directory (a default runs/ folder).
check_cwd_untouched() {
  [ -z "$(ls -A "$cwd")" ] || { fail "wrote in the working directory: $(ls -A "$cwd" | head -n 3 | tr '\n' ' ')"; rm -rf "${cwd:?}"/*; }
}

# record CATEGORY CASE: the verdict of the checks run since the case began.
record() {
  local verdict=PASS reason=''
  if [ ${#fails[@]} -gt 0 ]; then
    verdict=FAIL
    reason=$(printf '%s; ' "${fails[@]}")
    reason=${reason%; }
    [ -s "$err" ] && reason="$reason -- stderr: $(first_line)"
  elif [ "${HOSTILE_VERBOSE:-0}" = 1 ] && [ -s "$err" ]; then
    reason="stderr: $(first_line)"
  fi
  local us=$(( ${EPOCHREALTIME/./} - ${t0/./} ))
  local seconds=$((us / 1000000)).$(( (us / 100000) % 10 ))
  results+=("$1"$'\t'"$2"$'\t'"$verdict"$'\t'"$seconds"$'\t'"$reason")
  fails=()
}

# hostile CATEGORY CASE EXPECTED MENTION CMD ARGS...: run CMD with --out, expect one of
# the codes EXPECTED; a non-zero end must be one clean line naming MENTION.
hostile() {
  local category=$1 name=$2 expected=$3 mention=$4; shift 4
  begin_case
  local args=()
  mapfile -d '' args < <(with_out "$@")
  run_tool "${args[@]}"
  check_exit "$expected"
  if [ "$rc" -ne 0 ] && [ "$rc" -le 128 ] && [ "$rc" -ne 124 ]; then check_one_line "$mention"; fi
  if [ "$rc" -eq 2 ] || [ "$expected" = 2 ]; then check_no_folder; fi
  check_no_partial
  check_no_internals
  check_cwd_untouched
  record "$category" "$name"
}

# valid CATEGORY CASE PRODUCT CMD ARGS...: a run that must succeed (exit 0, the file
# PRODUCT written) under the same limits. Its folder is kept as $out for the cases after.
valid() {
  local category=$1 name=$2 product=$3; shift 3
  begin_case
  local args=()
  mapfile -d '' args < <(with_out "$@")
  run_tool "${args[@]}"
  check_exit 0
  [ "$rc" -ne 0 ] || [ -f "$out/$product" ] || fail "no $product"
  check_no_internals
  check_cwd_untouched
  record "$category" "$name"
}

# ---------------------------------------------------------------------------------------
# Generated inputs
# ---------------------------------------------------------------------------------------
# The catalog's baseline case, cut to 0.5 s.
"$exe" catalog baseline | sed 's/^\(  duration:\).*/\1 "0.5 s"/' > "$w/base.yaml"

# edit_case NAME SED-SCRIPT: $w/NAME.yaml, the baseline with SED-SCRIPT applied.
edit_case() { sed "$2" "$w/base.yaml" > "$w/$1.yaml"; }
# contact_case NAME: $w/NAME.yaml, the baseline with the contact section read from stdin.
contact_case() {
  local block; block=$(cat)
  awk -v block="$block" '/^contact:/ { print block; skip = 1; next }
                         skip && /^[a-z]/ { skip = 0 }
                         !skip' "$w/base.yaml" > "$w/$1.yaml"
}
# study NAME TEMPLATE [SED-SCRIPT]: $w/NAME.yaml, a study template with SED-SCRIPT applied.
study() { sed "${3:-}" "$w/$2.yaml" > "$w/$1.yaml"; }

cat > "$w/opt.yaml" <<'YAML'
name: hostile optimize
base: radial
scenarios:
  - name: spiral entry
    set: {run.integrator: rk4, run.duration: "0.5 s"}
design:
  - {name: k_S, path: vehicle.interaxle.shear_stiffness, lower: "1e4 lbf/ft", upper: "1e7 lbf/ft", scale: log}
  - {name: k_B, path: vehicle.interaxle.bending_stiffness, lower: "1e4 lbf*ft/rad", upper: "1e7 lbf*ft/rad", scale: log}
objective: {metric: wear_work, aggregate: weighted_sum}
solver: {algorithm: bobyqa, max_evaluations: 6, seed: 1}
threads: 1
YAML
cat > "$w/par.yaml" <<'YAML'
name: hostile pareto
base: radial
scenarios:
  - name: spiral entry
    set: {run.integrator: rk4, run.duration: "0.5 s"}
design:
  - {name: k_S, path: vehicle.interaxle.shear_stiffness, lower: "1e5 lbf/ft", upper: "1e7 lbf/ft", scale: log}
objectives: [critical_speed, wear_work]
pareto: {algorithm: nsga2, population: 8, generations: 1, seed: 3, reference: {critical_speed: "10 m/s", wear_work: 3}}
threads: 1
YAML
cat > "$w/sweep.yaml" <<'YAML'
name: hostile sweep
base: baseline
set: {run.duration: "0.5 s"}
grid:
  track.spiral_length: {from: 100, to: 150, count: 2, unit: ft}
threads: 2
YAML
cat > "$w/cal.yaml" <<'YAML'
name: hostile calibration
base: coulomb
parameters:
  - {name: T_CP0, path: vehicle.secondary.centreplate_breakout, lower: "150 lbf*ft", upper: "2400 lbf*ft", start: "909 lbf*ft"}
scenarios:
  - name: spiral entry
    set: {run.integrator: rk4, run.duration: "0.5 s"}
    trace: traces.csv
fit: {loss: cauchy, loss_scale: 3, max_iterations: 2}
YAML

# Profiles: the shared ones, and the worn wheel mis-scaled by 1000 two ways.
cp "$profiles/worn_high_mileage.prw" "$profiles/site_b_hr.prr" "$w/profiles/"
sed 's/^\( *units.len.f *=\).*/\1 1./' "$profiles/worn_high_mileage.prw" > "$w/profiles/wheel-mm-as-m.prw"
sed 's/^\( *units.len.f *=\).*/\1 1./' "$profiles/site_b_hr.prr" > "$w/profiles/rail-mm-as-m.prr"
awk '/point.end/ { p = 0 } p && NF >= 2 && $1 !~ /^!/ { printf "%.9g %.9g\n", $1 * 1000, $2 * 1000; next }
     { print } /point.begin/ { p = 1 }' "$profiles/worn_high_mileage.prw" > "$w/profiles/wheel-x1000.prw"
# A wheel with no flange: a plain 1:20 cone, 140 mm wide.
{ echo "y_mm,z_mm"; for y in $(seq 0 5 140); do echo "$y,$(awk -v y="$y" 'BEGIN { print -(y - 70) * 0.05 }')"; done; } \
  > "$w/profiles/cone.csv"
wheel_args=(--rail-gauge-side positive --wheel-flange-back 0)
profiles_block() {  # WHEEL [RAIL]: a contact section on the generated profiles folder
  printf 'contact:\n  type: profiles\n  profiles_dir: "%s"\n  wheel: %s\n  rail: %s\n' "$w/profiles" "$1" "${2:-site_b_hr.prr}"
  printf '  wheel_flange_back: "0 mm"\n  rail_gauge_side: positive\n  placement: na-freight\n'
  printf '  table_step: "0.05 mm"\n  table_half_range: "25 mm"\n'
}

# ---------------------------------------------------------------------------------------
# baseline: the valid runs the hostile ones are variations of
# ---------------------------------------------------------------------------------------
valid baseline "simulate the baseline, 0.5 s" summary.json simulate "$w/base.yaml"
valid baseline "contact: worn wheel on worn rail" contact_table.csv contact --wheel "$w/profiles/worn_high_mileage.prw" \
  --rail "$w/profiles/site_b_hr.prr" "${wheel_args[@]}" --no-figures
cp "$out/contact_table.csv" "$w/table.csv"
profiles_block worn_high_mileage.prw | contact_case profiles-ok
valid baseline "simulate with contact: profiles" summary.json simulate "$w/profiles-ok.yaml" --no-figures
printf 'contact:\n  type: table\n  file: table.csv\n' | contact_case table-ok
valid baseline "simulate with contact: table" summary.json simulate "$w/table-ok.yaml" --no-figures
valid baseline "study: 2 points" points.csv study "$w/sweep.yaml" --no-figures
valid baseline "optimize: 6 evaluations" summary.json optimize "$w/opt.yaml" --no-figures
valid baseline "pareto: 8 x 2 generations" front.csv pareto "$w/par.yaml" --no-figures
valid baseline "synth: coulomb, 0.5 s" traces.csv synth "$here/../design/catalog/coulomb.yaml" \
  --set run.integrator=rk4 'run.duration=0.5 s' --channels truck1_yaw,ws1_aoa --every 0.05
cp "$out/traces.csv" "$w/traces.csv" 2>/dev/null || : > "$w/traces.csv"
valid baseline "calibrate: 2 iterations" fit.json calibrate "$w/cal.yaml" --no-figures

# ---------------------------------------------------------------------------------------
# resource: short inputs asking for unbounded work or memory (refused before starting)
# ---------------------------------------------------------------------------------------
cat > "$w/sweep-1e12.yaml" <<'YAML'
name: a trillion points
base: baseline
grid:
  track.tangent_length: {from: 10, to: 20, count: 1000, unit: ft}
  track.spiral_length: {from: 100, to: 200, count: 1000, unit: ft}
  track.curve_length: {from: 400, to: 500, count: 1000, unit: ft}
  run.speed: {from: 40, to: 50, count: 1000, unit: ft/s}
YAML
hostile resource "sweep of 1e12 points (4 x 1000)" 2 "sweep-1e12.yaml&grid" study "$w/sweep-1e12.yaml"
study sweep-1e6 sweep-1e12 '/curve_length\|run.speed/d'
hostile resource "sweep of 1e6 points (2 x 1000)" 2 "sweep-1e6.yaml&grid" study "$w/sweep-1e6.yaml"
hostile resource "--speeds 5:60:1e9" 2 "--speeds" stability "$w/base.yaml" --speeds 5:60:1e9
hostile resource "--speeds 5:60:1000000000" 2 "--speeds" stability "$w/base.yaml" --speeds 5:60:1000000000
hostile resource "--speeds 5:60:1e300" 2 "--speeds" stability "$w/base.yaml" --speeds 5:60:1e300
edit_case duration-1e5 's/^\(  duration:\).*/\1 "1e5 s"/'
hostile resource "duration 1e5 s (bdf)" 2 "duration-1e5.yaml&run.duration" simulate "$w/duration-1e5.yaml"
hostile resource "duration 1e5 s via --set, rk4" 2 "run.duration|duration" simulate "$w/base.yaml" \
  --set 'run.duration=1e5 s' run.integrator=rk4
edit_case rk4-1e-12 's/^\(  integrator:\).*/\1 rk4/; s/^\(  rk4_step:\).*/\1 "1e-12 s"/'
hostile resource "rk4 step 1e-12 s" 2 "rk4-1e-12.yaml&rk4_step" simulate "$w/rk4-1e-12.yaml"
hostile resource "--dt 1e-12 --integrator rk4" 2 "--dt|rk4_step" simulate "$w/base.yaml" --integrator rk4 --dt 1e-12
edit_case thesis-1e-12 's/^\(  integrator:\).*/\1 rk4-thesis/; s/^\(  thesis_on_flange_step:\).*/\1 "1e-12 s"/'
hostile resource "rk4-thesis on-flange step 1e-12 s" 2 "thesis-1e-12.yaml&thesis_on_flange_step" simulate "$w/thesis-1e-12.yaml"
hostile resource "synth --every 1e-9" 2 "--every" synth "$w/base.yaml" --channels ws1_aoa --every 1e-9
# A 50 MB list under an unknown key, first in the file (reading should stop there) and
# last; a 12 MB one (under the file limit: the parser's memory must stay bounded).
big_list() { awk -v n="$1" 'BEGIN { printf "junk: ["; for (i = 0; i < n; i++) printf "1234567, "; print "0]" }'; }
{ big_list 5500000; cat "$w/base.yaml"; } > "$w/list-50mb-first.yaml"
{ cat "$w/base.yaml"; big_list 5500000; } > "$w/list-50mb-last.yaml"
{ big_list 1300000; cat "$w/base.yaml"; } > "$w/list-12mb.yaml"
hostile resource "50 MB list under an unknown key, first" 2 list-50mb-first.yaml simulate "$w/list-50mb-first.yaml"
hostile resource "50 MB list under an unknown key, last" 2 list-50mb-last.yaml simulate "$w/list-50mb-last.yaml"
hostile resource "12 MB list under an unknown key" 2 list-12mb.yaml simulate "$w/list-12mb.yaml"
{ sed '$d' "$w/opt.yaml"; big_list 1300000; } > "$w/study-list-12mb.yaml"
hostile resource "12 MB list in an optimize study" 2 study-list-12mb.yaml optimize "$w/study-list-12mb.yaml"
hostile resource "/dev/zero as a case" 2 /dev/zero simulate /dev/zero
hostile resource "/dev/urandom as a case" 2 /dev/urandom simulate /dev/urandom
hostile resource "/dev/zero as a study" 2 /dev/zero optimize /dev/zero
hostile resource "/dev/zero as a sweep" 2 /dev/zero study /dev/zero
hostile resource "/dev/urandom as a wheel profile" 2 /dev/urandom contact --wheel /dev/urandom \
  --rail "$w/profiles/site_b_hr.prr"
hostile resource "a folder as a case" 2 "$w/profiles" simulate "$w/profiles"
head -c 200000 /dev/urandom > "$w/random.yaml"
hostile resource "200 kB of random bytes as a case" 2 random.yaml simulate "$w/random.yaml"

# ---------------------------------------------------------------------------------------
# integer: counts, budgets, seeds, threads overflowing, negative or fractional
# ---------------------------------------------------------------------------------------
for v in 2.5 1e30 4294967297 -1 0; do
  study "maxev-$v" opt "s/max_evaluations: 6/max_evaluations: $v/"
  hostile integer "solver.max_evaluations $v" 2 "maxev-$v.yaml&solver.max_evaluations" optimize "$w/maxev-$v.yaml" --no-figures
done
for v in 2.5 -1 4294967296 99999999999999999999; do
  study "seed-$v" opt "s/seed: 1}/seed: $v}/"
  hostile integer "solver.seed $v" 2 "seed-$v.yaml&solver.seed" optimize "$w/seed-$v.yaml" --no-figures
done
for v in 0 1.5 4294967298 1e30; do
  study "othreads-$v" opt "s/^threads: 1/threads: $v/"
  hostile integer "optimize threads $v" 2 "othreads-$v.yaml&threads" optimize "$w/othreads-$v.yaml" --no-figures
  study "sthreads-$v" sweep "s/^threads: 2/threads: $v/"
  hostile integer "study threads $v" 2 "sthreads-$v.yaml&threads" study "$w/sthreads-$v.yaml" --no-figures
done
for v in 2.5 1e30 4294967297; do
  study "gen-$v" par "s/generations: 1,/generations: $v,/"
  hostile integer "pareto.generations $v" 2 "gen-$v.yaml&pareto.generations" pareto "$w/gen-$v.yaml" --no-figures
done
for v in 8.5 1e30 4294967304 -8; do
  study "pop-$v" par "s/population: 8,/population: $v,/"
  hostile integer "pareto.population $v" 2 "pop-$v.yaml&pareto.population" pareto "$w/pop-$v.yaml" --no-figures
done
study pseed-2.5 par 's/seed: 3,/seed: 3.5,/'
hostile integer "pareto.seed 3.5" 2 "pseed-2.5.yaml&pareto.seed" pareto "$w/pseed-2.5.yaml" --no-figures
for v in 2.5 1e30 -1; do
  study "iter-$v" cal "s/max_iterations: 2/max_iterations: $v/"
  hostile integer "fit.max_iterations $v" 2 "iter-$v.yaml&fit.max_iterations" calibrate "$w/iter-$v.yaml" --no-figures
done
for v in -1 2.5 1e30 4294967296; do
  hostile integer "synth --seed $v" 2 "--seed" synth "$w/base.yaml" --channels ws1_aoa --seed "$v"
done
study count-1e30 sweep 's/count: 2,/count: 1e30,/'
hostile integer "grid count 1e30" 2 "count-1e30.yaml&count" study "$w/count-1e30.yaml" --no-figures
hostile integer "--set run.bdf_max_order=1e30" 2 "bdf_max_order" simulate "$w/base.yaml" --set run.bdf_max_order=1e30
hostile integer "--set run.bdf_max_order=4294967298" 2 "bdf_max_order" simulate "$w/base.yaml" \
  --set run.bdf_max_order=4294967298

# ---------------------------------------------------------------------------------------
# geometry: mis-scaled profiles and tables (detected from their dimensions)
# ---------------------------------------------------------------------------------------
hostile geometry "contact: wheel in mm declared as m" 2 wheel-mm-as-m.prw contact \
  --wheel "$w/profiles/wheel-mm-as-m.prw" --rail "$w/profiles/site_b_hr.prr" "${wheel_args[@]}" --no-figures
hostile geometry "contact: wheel points x1000" 2 wheel-x1000.prw contact \
  --wheel "$w/profiles/wheel-x1000.prw" --rail "$w/profiles/site_b_hr.prr" "${wheel_args[@]}" --no-figures
hostile geometry "contact: rail in mm declared as m" 2 rail-mm-as-m.prr contact \
  --wheel "$w/profiles/worn_high_mileage.prw" --rail "$w/profiles/rail-mm-as-m.prr" "${wheel_args[@]}" --no-figures
hostile geometry "contact: wheel with no flange (a cone)" 2 cone.csv contact \
  --wheel "$w/profiles/cone.csv" --rail "$w/profiles/site_b_hr.prr" --rail-gauge-side positive --no-figures
profiles_block wheel-mm-as-m.prw | contact_case profiles-mm-as-m
hostile geometry "case contact: profiles, wheel mm as m" 2 "wheel-mm-as-m.prw|profiles-mm-as-m.yaml" \
  simulate "$w/profiles-mm-as-m.yaml" --no-figures
profiles_block wheel-x1000.prw | contact_case profiles-x1000
hostile geometry "case contact: profiles, wheel x1000" 2 "wheel-x1000.prw|profiles-x1000.yaml" \
  simulate "$w/profiles-x1000.yaml" --no-figures
profiles_block worn_high_mileage.prw rail-mm-as-m.prr | contact_case profiles-rail-mm
hostile geometry "case contact: profiles, rail mm as m" 2 "rail-mm-as-m.prr|profiles-rail-mm.yaml" \
  simulate "$w/profiles-rail-mm.yaml" --no-figures
awk -F, -v OFS=, 'NR > 1 { $1 = $1 * 1000 } { print }' "$w/table.csv" > "$w/table-mm.csv"
printf 'contact:\n  type: table\n  file: table-mm.csv\n' | contact_case table-mm
hostile geometry "contact table, excursions in mm" 2 "table-mm.csv|table-mm.yaml" simulate "$w/table-mm.yaml" --no-figures
awk -F, -v OFS=, 'NR > 1 { $2 = $2 * 1000; $3 = $3 * 1000 } { print }' "$w/table.csv" > "$w/table-r-mm.csv"
printf 'contact:\n  type: table\n  file: table-r-mm.csv\n' | contact_case table-r-mm
hostile geometry "contact table, radii in mm" 2 "table-r-mm.csv|table-r-mm.yaml" simulate "$w/table-r-mm.yaml" --no-figures

# ---------------------------------------------------------------------------------------
# meaningless: values outside their physical range, dropped units, ignored content
# ---------------------------------------------------------------------------------------
for v in 1e308 0 .nan nan .inf inf -.inf 50; do
  edit_case "mu-$v" "s/^\(    friction_coefficient:\).*/\1 $v/"
  hostile meaningless "friction coefficient $v" 2 "mu-$v.yaml&friction_coefficient" simulate "$w/mu-$v.yaml" --no-figures
done
hostile meaningless "--set friction_coefficient=1e308" 2 friction_coefficient simulate "$w/base.yaml" \
  --set vehicle.wheel_rail.friction_coefficient=1e308 --no-figures
edit_case nul-unit 's/^\(    mass:\) "76.6 slug"/\1 "76.6\x00 slug"/'
# A NUL is refused in the raw text, before YAML is parsed: the message gives file, line and
# column (the key is not known yet).
hostile meaningless "NUL byte before the unit (quoted)" 2 "nul-unit.yaml" simulate "$w/nul-unit.yaml" --no-figures
edit_case nul-bare 's/^\(    mass:\) "76.6 slug"/\1 76.6\x00slug/'
hostile meaningless "NUL byte in a plain value" 2 "nul-bare.yaml" simulate "$w/nul-bare.yaml" --no-figures
edit_case unitless-mass 's/^\(    mass:\) "76.6 slug"/\1 76.6/'
hostile meaningless "unit-less wheelset mass 76.6 (76.6 kg)" 2 "unitless-mass.yaml&wheelset.mass" simulate "$w/unitless-mass.yaml" --no-figures
edit_case unitless-spacing 's/^\(    half_contact_spacing:\).*/\1 2.46/'
hostile meaningless "unit-less half_contact_spacing 2.46 (m)" 2 "unitless-spacing.yaml&half_contact_spacing" simulate "$w/unitless-spacing.yaml" --no-figures
edit_case unitless-curve 's/^\(  degree_of_curve:\).*/\1 2.5/'
hostile meaningless "unit-less degree_of_curve 2.5 (rad)" 2 "unitless-curve.yaml&degree_of_curve" simulate "$w/unitless-curve.yaml" --no-figures
edit_case no-curvature '/^  degree_of_curve:/d'
hostile meaningless "missing curvature (no degree_of_curve, radius)" 2 "no-curvature.yaml&degree_of_curve|radius" simulate "$w/no-curvature.yaml" --no-figures
{ cat "$w/base.yaml"; printf -- '---\nname: second document\n'; } > "$w/two-docs.yaml"
hostile meaningless "two YAML documents in a case" 2 two-docs.yaml simulate "$w/two-docs.yaml" --no-figures
{ cat "$w/opt.yaml"; printf -- '---\nsolver: {max_evaluations: 1}\n'; } > "$w/two-docs-study.yaml"
hostile meaningless "two YAML documents in a study" 2 two-docs-study.yaml optimize "$w/two-docs-study.yaml" --no-figures
hostile meaningless "speed 1e6 m/s" 2 "run.speed" simulate "$w/base.yaml" --set 'run.speed=1e6 m/s' --no-figures
hostile meaningless "cant deficiency 89 deg" 2 "cant_deficiency" simulate "$w/base.yaml" --set 'run.cant_deficiency=89 deg' --no-figures
edit_case mass-1e30 's/^\(    mass:\) "76.6 slug"/\1 "1e30 kg"/'
hostile meaningless "wheelset mass 1e30 kg" 2 "mass-1e30.yaml&wheelset.mass" simulate "$w/mass-1e30.yaml" --no-figures
study weight-0 opt 's/^  - name: spiral entry$/  - name: spiral entry\n    weight: 0/'
hostile meaningless "scenario weight 0" 2 "weight-0.yaml&weight" optimize "$w/weight-0.yaml" --no-figures
study weight-nan opt 's/^  - name: spiral entry$/  - name: spiral entry\n    weight: .nan/'
hostile meaningless "scenario weight NaN" 2 "weight-nan.yaml&weight" optimize "$w/weight-nan.yaml" --no-figures
study dup-scenarios opt 's/^\(    set: .*\)$/\1\n  - name: spiral entry\n    set: {run.integrator: rk4, run.duration: "0.4 s"}/'
hostile meaningless "duplicate scenario names" 2 "dup-scenarios.yaml&spiral entry" optimize "$w/dup-scenarios.yaml" --no-figures
study dup-design opt 's/name: k_B,/name: k_S,/'
hostile meaningless "duplicate design names" 2 "dup-design.yaml&k_S" optimize "$w/dup-design.yaml" --no-figures
# Traces covering times outside the run (0.5 s): to 5 s, and from -1 s.
awk -F, -v OFS=, '/^[0-9.-]/ { $1 = sprintf("%.6f", $1 * 10) } { print }' "$w/traces.csv" > "$w/traces-long.csv"
awk -F, -v OFS=, '/^[0-9.-]/ { $1 = sprintf("%.6f", $1 - 1) } { print }' "$w/traces.csv" > "$w/traces-early.csv"
study trace-long cal 's/trace: traces.csv/trace: traces-long.csv/'
hostile meaningless "trace to 5 s, run of 0.5 s" 2 "traces-long.csv|trace-long.yaml" calibrate "$w/trace-long.yaml" --no-figures
study trace-early cal 's/trace: traces.csv/trace: traces-early.csv/'
hostile meaningless "trace from -1 s" 2 "traces-early.csv|trace-early.yaml" calibrate "$w/trace-early.yaml" --no-figures

# ---------------------------------------------------------------------------------------
# nonscalar: YAML keys that are not plain scalars
# ---------------------------------------------------------------------------------------
edit_case key-map-nested 's/^\(  wheelset:\)$/\1\n    {a: 1}: 2/'
hostile nonscalar "mapping key in vehicle.wheelset" 2 key-map-nested.yaml simulate "$w/key-map-nested.yaml" --no-figures
edit_case key-list-run 's/^\(run:\)$/\1\n  [a, b]: 1/'
hostile nonscalar "list key in run" 2 key-list-run.yaml simulate "$w/key-list-run.yaml" --no-figures
edit_case key-complex-contact 's/^\(contact:\)$/\1\n  ? {type: table}\n  : x/'
hostile nonscalar "complex key in contact" 2 key-complex-contact.yaml simulate "$w/key-complex-contact.yaml" --no-figures
study key-design opt 's/^  - {name: k_B,/  - {[x]: 1, name: k_B,/'
hostile nonscalar "list key in a design entry" 2 key-design.yaml optimize "$w/key-design.yaml" --no-figures
study key-solver opt 's/^solver: {/solver: {{a: 1}: 2, /'
hostile nonscalar "mapping key in solver" 2 key-solver.yaml optimize "$w/key-solver.yaml" --no-figures
study key-grid sweep 's/^grid:$/grid:\n  [track.spiral_length]: ["100 ft", "150 ft"]/; /{from: 100/d'
hostile nonscalar "list key in a sweep grid" 2 key-grid.yaml study "$w/key-grid.yaml" --no-figures
study key-reference par 's/reference: {/reference: {[a]: 1, /'
hostile nonscalar "list key in pareto.reference" 2 key-reference.yaml pareto "$w/key-reference.yaml" --no-figures
study key-fit cal 's/^fit: {/fit: {{x: 1}: 2, /'
hostile nonscalar "mapping key in calibration fit" 2 key-fit.yaml calibrate "$w/key-fit.yaml" --no-figures
study key-param cal 's/^  - {name: T_CP0,/  - {[p]: 1, name: T_CP0,/'
hostile nonscalar "list key in a calibration parameter" 2 key-param.yaml calibrate "$w/key-param.yaml" --no-figures

# ---------------------------------------------------------------------------------------
# cli: options with values they cannot take
# ---------------------------------------------------------------------------------------
contact_cli=(--wheel "$w/profiles/worn_high_mileage.prw" --rail "$w/profiles/site_b_hr.prr" "${wheel_args[@]}" --no-figures)
for v in inf nan 1e308 -inf; do
  hostile cli "contact --cant $v" 2 "--cant" contact "${contact_cli[@]}" --cant "$v"
done
hostile cli "contact --gauge 1e308" 2 "--gauge" contact "${contact_cli[@]}" --gauge 1e308
hostile cli "contact --step 1e-300" 2 "--step" contact "${contact_cli[@]}" --step 1e-300
hostile cli "contact --half-range nan" 2 "--half-range" contact "${contact_cli[@]}" --half-range nan
hostile cli "--set garbage (no '=')" 2 "garbage|--set" simulate "$w/base.yaml" --set garbage
hostile cli "--set '=5' (no key)" 2 "--set|=5" simulate "$w/base.yaml" --set =5
hostile cli "--set run.speed= (no value)" 2 "run.speed" simulate "$w/base.yaml" --set run.speed=
hostile cli "--set malformed YAML value" 2 "run.speed|--set" simulate "$w/base.yaml" --set 'run.speed=[1, 2'
hostile cli "--set unknown key" 2 "run.sped" simulate "$w/base.yaml" --set 'run.sped=40 ft/s'
hostile cli "--set key with a space" 2 "--set|run. speed" simulate "$w/base.yaml" --set 'run. speed=40 ft/s'
hostile cli "--set on a study: garbage" 2 "garbage|--set" optimize "$w/opt.yaml" --set '@@@' --no-figures
hostile cli "unknown option" 2 "--frobnicate" simulate "$w/base.yaml" --frobnicate
hostile cli "unknown subcommand" 2 "frobnicate" frobnicate
hostile cli "--dt nan" 2 "--dt" simulate "$w/base.yaml" --integrator rk4 --dt nan
hostile cli "--dt -1" 2 "--dt" simulate "$w/base.yaml" --integrator rk4 --dt -1
hostile cli "--integrator euler" 2 "--integrator|euler" simulate "$w/base.yaml" --integrator euler
hostile cli "--speeds garbage" 2 "--speeds" stability "$w/base.yaml" --speeds a:b:c
hostile cli "--speeds 60:5:10 (reversed)" 2 "--speeds" stability "$w/base.yaml" --speeds 60:5:10
hostile cli "--speeds nan:60:10" 2 "--speeds" stability "$w/base.yaml" --speeds nan:60:10
hostile cli "synth --noise nan" 2 "--noise" synth "$w/base.yaml" --channels ws1_aoa --noise nan
hostile cli "synth --every 0" 2 "--every" synth "$w/base.yaml" --channels ws1_aoa --every 0
hostile cli "synth --channels unknown" 2 "--channels|ws9_aoa" synth "$w/base.yaml" --channels ws9_aoa

# ---------------------------------------------------------------------------------------
# crash: inputs that once reached a segmentation fault or an abort
# ---------------------------------------------------------------------------------------
study mass-neg opt 's/^  - {name: k_B,.*$/  - {name: m_C, path: vehicle.carbody.mass, lower: "-1000 kg", upper: "50000 kg"}/'
hostile crash "optimize: carbody mass bounds from -1000 kg" 2 mass-neg.yaml optimize "$w/mass-neg.yaml" --no-figures
study mass-zero opt 's/^  - {name: k_B,.*$/  - {name: m_W, path: vehicle.wheelset.mass, lower: "0 kg", upper: "2000 kg"}/'
hostile crash "optimize: wheelset mass bounds from 0 kg" 2 mass-zero.yaml optimize "$w/mass-zero.yaml" --no-figures
study mass-slug opt 's/^  - {name: k_B,.*$/  - {name: m_W, path: vehicle.wheelset.mass, lower: "-10 slug", upper: "100 slug"}/'
hostile crash "optimize: wheelset mass bounds from -10 slug" 2 mass-slug.yaml optimize "$w/mass-slug.yaml" --no-figures
study mass-tiny opt 's/^  - {name: k_B,.*$/  - {name: m_W, path: vehicle.wheelset.mass, lower: "1e-30 kg", upper: "2000 kg", scale: log}/'
hostile crash "optimize: wheelset mass bounds from 1e-30 kg" 2 "mass-tiny.yaml&design[1]" optimize "$w/mass-tiny.yaml" --no-figures
study mass-pareto par 's/^  - {name: k_S,.*$/  - {name: m_B, path: vehicle.truck.bolster_mass, lower: "-100 kg", upper: "1000 kg"}/'
hostile crash "pareto: bolster mass bounds from -100 kg" 2 mass-pareto.yaml pareto "$w/mass-pareto.yaml" --no-figures
study cal-neg cal 's/lower: "150 lbf\*ft"/lower: "-150 lbf*ft"/'
hostile crash "calibrate: breakout bounds from -150 lbf*ft" 2 cal-neg.yaml calibrate "$w/cal-neg.yaml" --no-figures
# A tiny sigma: below 1e-9 in SI (finer than any instrument resolves, kMinimumSigma in
# design/input/trace_io.hpp) is a meaningless value, refused; a small one above it must not
# crash the covariance: the fit ends (0), reporting what it could not determine, or fails
# as a run (1), never a signal.
sigma_row() { awk -F, -v OFS=, -v s="$1" '$1 == "sigma" { for (i = 2; i <= NF; i++) $i = s } { print }' "$w/traces.csv"; }
sigma_row 1e-300 > "$w/traces-sigma-1e-300.csv"
sigma_row 1e-15 > "$w/traces-sigma-1e-15.csv"
sigma_row 1e-8 > "$w/traces-sigma-1e-8.csv"
study sigma-1e-300 cal 's/trace: traces.csv/trace: traces-sigma-1e-300.csv/'
hostile crash "calibrate: trace sigma 1e-300" 2 "traces-sigma-1e-300.csv|sigma-1e-300.yaml&sigma" calibrate "$w/sigma-1e-300.yaml" --no-figures
study sigma-1e-15 cal 's/trace: traces.csv/trace: traces-sigma-1e-15.csv/'
hostile crash "calibrate: trace sigma 1e-15" 2 "traces-sigma-1e-15.csv&sigma" calibrate "$w/sigma-1e-15.yaml" --no-figures
study sigma-1e-8 cal 's/trace: traces.csv/trace: traces-sigma-1e-8.csv/'
hostile crash "calibrate: trace sigma 1e-8 (no crash)" "0|1" "sigma-1e-8.yaml|traces-sigma-1e-8.csv|covariance" \
  calibrate "$w/sigma-1e-8.yaml" --no-figures
study sigma-key cal 's/^\(    trace: traces.csv\)$/\1\n    sigma: {ws1_aoa: "1e-300 rad", truck1_yaw: "1e-300 rad"}/'
hostile crash "calibrate: study sigma 1e-300 rad" 2 "sigma-key.yaml&sigma" calibrate "$w/sigma-key.yaml" --no-figures

# ---------------------------------------------------------------------------------------
# lock: two processes resuming the same folder at once; the second is refused (the issue
# gives no code for a folder in use: 1 or 2, in one line saying so), the first goes on
# ---------------------------------------------------------------------------------------
check_lock() {
  begin_case
  study lock-short opt 's/"0.5 s"/"2 s"/; s/max_evaluations: 6/max_evaluations: 3/'
  study lock-long opt 's/"0.5 s"/"2 s"/; s/max_evaluations: 6/max_evaluations: 60/'
  run_tool optimize "$w/lock-short.yaml" --out "$out" --no-figures      # the folder to resume
  [ "$rc" -eq 0 ] || fail "preparing the folder: exit $rc"
  local first_err=$logs/$n.first.err
  (cd "$cwd" && ulimit -v "$vmem_kb" && exec timeout -k 5 "$time_limit" "$exe" optimize "$w/lock-long.yaml" \
     --out "$out" --resume --no-figures) > /dev/null 2> "$first_err" < /dev/null &
  bg_pid=$!
  local i=0
  while [ ! -e "$out/.truckopt.lock" ] && [ $i -lt 100 ]; do sleep 0.05; i=$((i + 1)); done
  if ! kill -0 "$bg_pid" 2>/dev/null; then fail "the first run ended before the second started"; fi
  run_tool optimize "$w/lock-long.yaml" --out "$out" --resume --no-figures
  check_exit "1|2"
  [ "$rc" -eq 0 ] || check_one_line "in use"
  check_no_internals
  local first_rc=0
  wait "$bg_pid" || first_rc=$?
  bg_pid=0
  [ "$first_rc" -eq 0 ] || fail "the first run ended with $first_rc ($(head -n 1 "$first_err"))"
  check_cwd_untouched
  record lock "second optimize --resume of a folder in use"
}
check_lock

# ---------------------------------------------------------------------------------------
# store: an optimisation whose evaluation database cannot grow (a full disk, here a file
# size limit of 128 KiB, a few evaluations in) ends with the database's error, keeps the
# evaluations it has (for --resume) and reports no result: the solvers' callbacks once
# kept only their own status ("nlopt failure") and the run wrote a best design. The limit
# is met by SQLite's write-ahead log, about 16 KiB a committed evaluation (the database
# itself holds all 41 in 32 KiB): the 6th evaluation here, the 41st near 700 KiB; at 68
# KiB or less the baseline's, before the solver starts, which proves nothing, hence the
# check that the solver's evaluations had begun
# ---------------------------------------------------------------------------------------
check_store_full() {
  begin_case
  study store-full opt 's/max_evaluations: 6/max_evaluations: 40/'
  stdout=$logs/$n.out err=$logs/$n.err
  (cd "$cwd" && trap '' XFSZ && ulimit -v "$vmem_kb" && ulimit -f 128 &&
     exec timeout -k 5 "$time_limit" "$exe" optimize "$w/store-full.yaml" --out "$out" --no-figures) \
    > "$stdout" 2> "$err" < /dev/null
  rc=$?
  check_exit "1|2"
  local last evaluated
  last=$(tail -n 1 "$err")
  [[ $last == "truckopt: "*"evaluations.db"* ]] || fail "the last line does not name evaluations.db"
  evaluated=$(grep -c '^truckopt: evaluation [0-9]*/' "$err")
  [ "$evaluated" -ge 3 ] || fail "the store failed after $evaluated evaluations, not in the solver's"
  local f
  for f in summary.json best.yaml history.csv before_after.csv; do
    [ ! -e "$out/$f" ] || fail "$f written after the store failed"
  done
  [ -f "$out/evaluations.db" ] || fail "the evaluations made are not kept"
  check_no_partial
  check_no_internals
  check_cwd_untouched
  record store "optimize whose evaluation database cannot grow"
}
check_store_full

# ---------------------------------------------------------------------------------------
# reuse: an output folder written again by another command
# REUSE RULE (being decided, issue 16 "Reusing an output folder"): for now this checks only
# that a rerun into the same folder leaves no file of the previous run that the new run
# would not write itself; a refusal (non-zero exit, one line, the folder as it was) also
# passes. Adjust check_reuse when the rule is decided.
# ---------------------------------------------------------------------------------------
listing() { (cd "$1" && find . -type f ! -name '.truckopt.lock' | sort); }
# check_reuse CASE FIRST-ARGS -- SECOND-ARGS: FIRST into a folder, then SECOND into it,
# compared with SECOND into a fresh folder.
check_reuse() {
  local name=$1; shift
  local first=() second=()
  while [ "$1" != -- ]; do first+=("$1"); shift; done; shift
  second=("$@")
  begin_case
  local fresh=$outs/case-$n-fresh
  run_tool "${first[0]}" --out "$out" "${first[@]:1}"
  [ "$rc" -eq 0 ] || fail "first run: exit $rc"
  local before; before=$(listing "$out")
  run_tool "${second[0]}" --out "$fresh" "${second[@]:1}"
  [ "$rc" -eq 0 ] || fail "second run into a fresh folder: exit $rc"
  local expected; expected=$(listing "$fresh")
  run_tool "${second[0]}" --out "$out" "${second[@]:1}"
  check_no_internals
  if [ "$rc" -ne 0 ]; then                 # refused: one line, the folder untouched
    check_one_line "$out"
    [ "$(listing "$out")" = "$before" ] || fail "refused, but the folder changed"
  else
    local left
    left=$(comm -23 <(listing "$out") <(printf '%s\n' "$expected") | sed 's|^\./||' | tr '\n' ' ')
    [ -z "$left" ] || fail "REUSE RULE: files of the previous run left: $left"
  fi
  check_cwd_untouched
  record reuse "$name"
}
check_reuse "simulate, then contact into the same folder" simulate "$w/base.yaml" -- \
  contact "${contact_cli[@]}"
check_reuse "study, then simulate into the same folder" study "$w/sweep.yaml" --no-figures -- \
  simulate "$w/base.yaml" --no-figures
check_reuse "simulate with figures, then --no-figures" simulate "$w/base.yaml" -- \
  simulate "$w/base.yaml" --no-figures
check_reuse "optimize, then simulate into the same folder" optimize "$w/opt.yaml" --no-figures -- \
  simulate "$w/base.yaml" --no-figures

# ---------------------------------------------------------------------------------------
# The table
# ---------------------------------------------------------------------------------------
failed=0
printf '%-12s %-46s %-6s %5s  %s\n' category case result s reason
for r in "${results[@]}"; do
  IFS=$'\t' read -r category name verdict seconds reason <<< "$r"
  printf '%-12s %-46s %-6s %5s  %s\n' "$category" "$name" "$verdict" "$seconds" "$reason"
  [ "$verdict" = PASS ] || failed=$((failed + 1))
done
echo "${#results[@]} cases, $failed failed (memory limit $vmem_kb KiB, $time_limit s a command)"
[ "$failed" -eq 0 ]
