#!/bin/sh
# report.html opens in headless Chromium from the file system: no console messages, no
# failed loads, every figure embedded, and the run's key numbers on the page (the studies
# issue's acceptance check). Usage: report_chromium.sh TRUCKOPT CHROMIUM [SCREENSHOT]
set -eu
exe=$1
chromium=$2
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
"$exe" simulate --out "$out/run" > /dev/null
test -f "$out/run/report.html"
# Chromium refuses root without --no-sandbox; CI machines often run as root.
flags="--headless --no-sandbox --disable-gpu --hide-scrollbars --enable-logging=stderr --v=0"
url="file://$out/run/report.html"
$chromium $flags --dump-dom "$url" > "$out/dom.html" 2> "$out/log.txt"
$chromium $flags --window-size=1200,2400 --screenshot="$out/shot.png" "$url" > /dev/null 2>> "$out/log.txt"
# Console messages and failed loads: the page has no scripts and loads nothing.
if grep -E "CONSOLE|Failed to load|ERR_FILE_NOT_FOUND|Not allowed to load" "$out/log.txt"; then
  echo "report.html logged errors" >&2
  exit 1
fi
# Every figure of the folder is on the page as an image.
pngs=$(ls "$out/run"/*.png | wc -l)
imgs=$(grep -o '<img' "$out/dom.html" | wc -l)
[ "$pngs" -gt 0 ] && [ "$imgs" -eq "$pngs" ] || { echo "$imgs images for $pngs figures" >&2; exit 1; }
# The key numbers: peak flange force and total wear work as summary.json has them.
for key in peak_flange_force_N total_wear_work_J rhs_evaluations; do
  value=$(sed -n "s/^  \"$key\": \([0-9.e+-]*\),\{0,1\}$/\1/p" "$out/run/summary.json")
  shown=$(printf '%.6g' "$value")
  grep -q ">$shown<" "$out/dom.html" || { echo "$key $shown not on the page" >&2; exit 1; }
done
grep -q "Status: <b class=\"status-ok\">ok</b>" "$out/dom.html"
# The screenshot is a real page (several figures and tables: well over 50 kB).
[ "$(stat -c %s "$out/shot.png")" -gt 50000 ]
[ $# -lt 3 ] || cp "$out/shot.png" "$3"
echo "report.html renders in headless Chromium with its key numbers"
