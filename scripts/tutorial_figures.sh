#!/usr/bin/env bash
# Runs docs/tutorial.md's commands (its ```sh blocks, in order) in an empty folder beside
# ../shared and copies the figures the tutorial shows into docs/tutorial/. Run from the
# repository root after building (about a minute).
set -euo pipefail
cd "$(dirname "$0")/.."
exe=${TRUCKOPT_EXE:-./build/bin/truckopt}
bin=$(cd "$(dirname "$exe")" && pwd)
root=$(pwd)
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
mkdir -p "$tmp/work"
ln -s "$(cd ../shared && pwd)" "$tmp/shared"
awk '/^```sh$/ {on = 1; next} /^```$/ {on = 0} on' docs/tutorial.md > "$tmp/tutorial.sh"
(cd "$tmp/work" && PATH="$bin:$PATH" bash -euo pipefail "$tmp/tutorial.sh" > "$tmp/log.txt" 2>&1) ||
  { cat "$tmp/log.txt" >&2; exit 1; }
mkdir -p docs/tutorial
for f in contact/contact_geometry.png new-against-worn/overlay.png front/front.png; do
  cp "$tmp/work/$f" "$root/docs/tutorial/$(basename "$f")"
done
