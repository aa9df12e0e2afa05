#!/usr/bin/env bash
# Installs the Debian 12 packages truckopt needs, only those that are missing.
set -euo pipefail
packages=(
  cmake g++ make git pkg-config
  libeigen3-dev          # model/: linear algebra
  libyaml-cpp-dev        # design/: case files
  libcli11-dev           # design/: command line
  libfmt-dev             # design/: formatting
  nlohmann-json3-dev     # design/: summary.json
  libsqlite3-dev         # design/: evaluation database
  sqlite3                # tests/: the killed-and-resumed optimisation reads the database
  libnlopt-cxx-dev       # problems/: NLopt
  coinor-libipopt-dev    # problems/: Ipopt
  libpagmo-dev           # problems/: multi-objective (NSGA-II, MOEA/D, NSPSO)
  libceres-dev           # problems/: calibration (Ceres Solver)
  libboost-dev           # problems/: Sobol quasi-random points for sensitivity analysis
  libsundials-dev        # model/integrators: the stiff integrator (CVODE)
  libopenmpi-dev openmpi-bin  # problems/: evaluation across machines (mpirun)
  libgtest-dev           # tests/
  libbenchmark-dev       # bench/ (opt-in: -DTRUCKOPT_BUILD_BENCH=ON)
  gnuplot-nox            # design/: figures
  jq                     # scripts/: reading summary.json in the study scripts
  chromium               # tests/: report.html checked in headless Chromium
  clang                  # fuzz/: the libFuzzer harnesses (scripts/fuzz.sh)
  pybind11-dev python3-dev python3-numpy  # python/: the Python module
  python3-pytest python3-scipy            # python/tests: its suite (scipy drives an optimisation)
)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  echo "install-deps: installing ${missing[*]}" >&2
  SUDO=""
  [ "$(id -u)" -ne 0 ] && SUDO="sudo"
  $SUDO apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq "${missing[@]}" >/dev/null
fi
