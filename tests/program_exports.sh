#!/bin/sh
# Each program given exports truckopt's symbols and nothing of the C++ runtime or the
# libraries it carries (cmake/program_exports.list): a solver module's libraries, which
# bind the shared libstdc++, must never bind to the program's copies of its code. Data of
# the C library that the program copied in (name@GLIBC_...) is the C library's, shared by
# both runtimes. Usage: program_exports.sh PROGRAM...
status=0
for program in "$@"; do
  foreign=$(nm -D --defined-only -C "$program" | cut -d' ' -f3- |
            grep -v -e '^truckopt::' -e '^typeinfo for truckopt::' -e '^typeinfo name for truckopt::' \
                    -e '^vtable for truckopt::' -e '@GLIBC_')
  count=$(nm -D --defined-only "$program" | grep -c ' _ZN8truckopt')
  if [ -n "$foreign" ]; then
    echo "$program exports symbols that are not truckopt's:"
    echo "$foreign" | head -20
    status=1
  elif [ "$count" -eq 0 ]; then
    echo "$program exports none of truckopt's functions: the modules could not resolve them"
    status=1
  else
    echo "$program: $count of truckopt's symbols exported, nothing else"
  fi
done
exit $status
