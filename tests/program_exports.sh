#!/bin/sh
# Each program given exports truckopt's symbols (cmake/program_exports.list) and none that
# the shared C++ runtime defines: a solver module's libraries, which bind the shared
# libstdc++, must never bind to the program's copies of its code. Data of the C library
# that the program copied in (name@GLIBC_...) is the C library's, shared by both runtimes.
# Usage: program_exports.sh LIBSTDCXX_SO PROGRAM...
runtime=$1
shift
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
nm -D --defined-only "$runtime" | awk '{print $3}' | sed 's/@.*//' | sort -u > "$tmp/runtime"
status=0
for program in "$@"; do
  nm -D --defined-only "$program" | awk '{print $3}' | grep -v '@GLIBC_' | sort -u > "$tmp/exports"
  shared=$(comm -12 "$tmp/runtime" "$tmp/exports")
  foreign=$(c++filt < "$tmp/exports" | grep -v 'truckopt::')
  count=$(grep -c '^_ZN8truckopt' "$tmp/exports")
  if [ -n "$shared" ]; then
    echo "$program exports symbols of the C++ runtime ($runtime):"
    echo "$shared" | c++filt | head -20
    status=1
  elif [ -n "$foreign" ]; then
    echo "$program exports symbols that are not truckopt's:"
    echo "$foreign" | head -20
    status=1
  elif [ "$count" -eq 0 ]; then
    echo "$program exports none of truckopt's functions: the modules could not resolve them"
    status=1
  else
    echo "$program: $count of truckopt's functions among $(wc -l < "$tmp/exports") exports, none of the runtime's"
  fi
done
exit $status
