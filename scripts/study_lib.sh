# Shared by the scripts that regenerate results/: source it after setting $out.
#
# fresh NAME COMMAND...: runs COMMAND --out $out/NAME.tmp and moves the folder into place
# only when it finished, so an interrupted regeneration leaves the old result whole. Exit
# code 1 (a run that stopped early, e.g. off the contact table) is a result, kept with its
# status in summary.json.
fresh() {
  rm -rf "$out/$1.tmp"
  local rc=0
  "${@:2}" --out "$out/$1.tmp" || rc=$?
  [ "$rc" -le 1 ] || exit "$rc"
  rm -f "$out/$1.tmp/plots.gp"
  rm -rf "$out/$1" && mv "$out/$1.tmp" "$out/$1"
}
