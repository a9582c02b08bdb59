#!/usr/bin/env bash
# Installs erythro's build and test dependencies from Debian 12 packages (run as root).
set -euo pipefail
packages=(
  g++ cmake ninja-build pkg-config git
  libeigen3-dev          # Eigen: vectors, small dense algebra
  liblbfgspp-dev         # LBFGS++: L-BFGS minimiser (header-only, on Eigen)
  libtomlplusplus-dev    # toml++: case files and the preset data file
  nlohmann-json3-dev     # nlohmann-json: summary.json and `erythro energy` output
  libcli11-dev           # CLI11: command-line parsing
  libfmt-dev             # fmt: formatting of messages and tables
  libgtest-dev libgmock-dev   # GoogleTest: unit tests under ctest
  libbenchmark-dev       # Google Benchmark: benchmarks
  libsqlite3-dev         # SQLite: the results database of sweeps
  libopenmpi-dev openmpi-bin   # OpenMPI: sweeps across the ranks of a cluster job
  libceres-dev           # Ceres Solver: least-squares calibration of the coefficients
  libsuitesparse-dev     # SuiteSparse CHOLMOD (+ METIS): Newton's sparse Cholesky factorisation
  librsvg2-dev           # librsvg + cairo: the PNG copy of every SVG plot
  chromium               # headless Chromium: the browser test of report.html (tests only)
  clang-14               # clang 14: the compiler of the `fuzz` preset (scripts/fuzz.sh)
  libclang-rt-14-dev     # compiler-rt: libFuzzer's runtime (-fsanitize=fuzzer) and clang's ASan/UBSan
  libfuzzer-14-dev       # libFuzzer as a library (libFuzzer.a, for fuzzing outside clang's driver)
)
# Node.js + npm (the browser test's playwright-core, and rebuilding the report script): the
# machine's own when it has one, else Debian's.
command -v node > /dev/null || packages+=(nodejs npm)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if ((${#missing[@]})); then
  export DEBIAN_FRONTEND=noninteractive
  apt-get update -qq
  apt-get install -y -qq --no-install-recommends "${missing[@]}"
fi
echo "erythro dependencies present: ${packages[*]}"
