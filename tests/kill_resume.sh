#!/bin/sh
# A long optimisation killed in the middle loses no finished evaluation (the hardening
# issue's acceptance check): SIGKILL leaves evaluations.db intact with every evaluation
# finished before the kill, --resume answers them from it and ends where an uninterrupted
# run ends; SIGINT ends the run with 130 and says how to resume.
# Usage: kill_resume.sh TRUCKOPT
set -eu
exe=$1
out=$(mktemp -d)
trap 'kill -9 $pid 2>/dev/null || true; rm -rf "$out"' EXIT
pid=0
cat > "$out/study.yaml" <<'YAML'
name: killed study
base: radial
scenarios:
  - name: spiral entry
    set: {run.integrator: rk4, run.duration: "4 s", run.output_interval: "10 ms"}
design:
  - {name: k_S, path: vehicle.interaxle.shear_stiffness, lower: "1e4 lbf/ft", upper: "1e7 lbf/ft", scale: log}
  - {name: k_B, path: vehicle.interaxle.bending_stiffness, lower: "1e4 lbf*ft/rad", upper: "1e7 lbf*ft/rad", scale: log}
objective: {metric: wear_work, aggregate: weighted_sum}
solver: {algorithm: bobyqa, max_evaluations: 24, seed: 1}
YAML
rows() { sqlite3 "$1/evaluations.db" "SELECT count(*) FROM evaluations" 2>/dev/null || echo 0; }
wait_rows() {  # folder, count: until the database holds that many evaluations
  i=0
  while [ "$(rows "$1")" -lt "$2" ]; do
    i=$((i + 1)); [ $i -lt 600 ] || { echo "no progress" >&2; exit 1; }
    sleep 0.1
  done
}

# The reference: the same study, uninterrupted.
"$exe" optimize "$out/study.yaml" --out "$out/whole" --no-figures > /dev/null 2>&1

# SIGKILL after a few evaluations.
"$exe" optimize "$out/study.yaml" --out "$out/killed" --no-figures > /dev/null 2>&1 &
pid=$!
wait_rows "$out/killed" 5
kill -9 $pid
wait $pid 2>/dev/null || true
[ "$(sqlite3 "$out/killed/evaluations.db" "PRAGMA integrity_check")" = ok ]
before=$(rows "$out/killed")
sqlite3 "$out/killed/evaluations.db" "SELECT x, fitness FROM evaluations ORDER BY x" > "$out/before.txt"
[ "$before" -ge 5 ] && [ "$before" -lt 24 ] || { echo "killed after $before evaluations" >&2; exit 1; }

# --resume: every evaluation finished before the kill is still there, answered, not rerun.
"$exe" optimize "$out/study.yaml" --out "$out/killed" --resume --no-figures > /dev/null 2>&1
sqlite3 "$out/killed/evaluations.db" "SELECT x, fitness FROM evaluations ORDER BY x" > "$out/after.txt"
missing=$(comm -23 "$out/before.txt" "$out/after.txt" | wc -l)
[ "$missing" -eq 0 ] || { echo "$missing evaluations lost" >&2; exit 1; }
reused=$(sed -n 's/^ *"reused": \([0-9]*\).*/\1/p' "$out/killed/summary.json" | head -1)
[ "$reused" -ge "$before" ] || { echo "reused $reused of $before" >&2; exit 1; }
best() { sed -n 's/^ *"best_objective": \(.*\),$/\1/p' "$1/summary.json"; }
[ "$(best "$out/killed")" = "$(best "$out/whole")" ] || { echo "resumed run ends elsewhere" >&2; exit 1; }

# SIGINT: exit 130 with the resume command, the database intact.
"$exe" optimize "$out/study.yaml" --out "$out/interrupted" --no-figures > /dev/null 2> "$out/err.txt" &
pid=$!
wait_rows "$out/interrupted" 3
kill -INT $pid
rc=0
wait $pid || rc=$?
[ "$rc" -eq 130 ] || { echo "SIGINT ended with $rc" >&2; exit 1; }
grep -q "Resume with: truckopt optimize .* --out $out/interrupted --resume" "$out/err.txt"
[ "$(sqlite3 "$out/interrupted/evaluations.db" "PRAGMA integrity_check")" = ok ]
echo "killed after $before evaluations: none lost, $reused reused on --resume; SIGINT said how to resume"
