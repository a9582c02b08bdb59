#!/usr/bin/env bash
# Installs erythro's dependencies from Debian 12 packages (run as root); what is present is kept.
#   bash scripts/install-deps.sh            # building and running erythro (the README's first command)
#   bash scripts/install-deps.sh --python   # ... and the Python package (build/<preset>/python)
#   bash scripts/install-deps.sh --notebooks  # ... and Jupyter with matplotlib, for examples/*.ipynb
#   bash scripts/install-deps.sh --test     # everything the test suite needs (scripts/test.sh, CI)
set -euo pipefail
want_python=0 want_notebooks=0 want_test=0
for a in "$@"; do
  case "$a" in
    --python) want_python=1 ;;
    --notebooks) want_python=1 want_notebooks=1 ;;
    --test) want_python=1 want_test=1 ;;
    *) echo "install-deps.sh: unknown option $a (allowed: --python, --notebooks, --test)" >&2; exit 2 ;;
  esac
done
# Building and running erythro.
packages=(
  g++ cmake ninja-build pkg-config
  libeigen3-dev          # Eigen: vectors, small dense algebra
  liblbfgspp-dev         # LBFGS++: L-BFGS minimiser (header-only, on Eigen)
  libtomlplusplus-dev    # toml++: case files and the preset data file
  nlohmann-json3-dev     # nlohmann-json: summary.json and `erythro energy` output
  libcli11-dev           # CLI11: command-line parsing
  libfmt-dev             # fmt: formatting of messages and tables
  libsqlite3-dev         # SQLite: the results database of sweeps
  libceres-dev           # Ceres Solver: least-squares calibration of the coefficients
  libsuitesparse-dev     # SuiteSparse CHOLMOD (+ METIS): Newton's sparse Cholesky factorisation
  librsvg2-dev           # librsvg + cairo: the PNG copy of every SVG plot
  libpng-dev             # libpng: encodes those PNGs
)
# The Python package (pybind11 module + numpy arrays).
if ((want_python)); then
  packages+=(
    python3-dev          # the interpreter's headers, for the module
    pybind11-dev         # pybind11: the Python bindings (python/src)
    python3-numpy        # numpy: positions, curves and shapes as arrays
  )
fi
# Running the example notebooks (the test suite executes them with nbconvert; the notebook server is
# for a user who opens them).
if ((want_notebooks || want_test)); then
  packages+=(
    jupyter-nbconvert      # nbconvert: executes the notebooks (the test suite)
    python3-ipykernel      # the notebooks' Python kernel
    python3-matplotlib     # the notebooks' figures
    python3-nbformat       # notebook files (examples/make_notebooks.py writes them)
  )
fi
if ((want_notebooks)); then packages+=(jupyter-notebook); fi   # the notebook server: jupyter notebook examples/
# The test suite.
if ((want_test)); then
  packages+=(
    git
    libgtest-dev libgmock-dev   # GoogleTest: unit tests under ctest
    libbenchmark-dev       # Google Benchmark: benchmarks
    libopenmpi-dev openmpi-bin   # OpenMPI: sweeps across the ranks of a cluster job (and its test)
    python3-pytest         # pytest: the Python package's tests (python/tests)
    python3-pandas         # pandas: erythro.results_table as a DataFrame (tested)
    chromium               # headless Chromium: the browser test of report.html
    clang-14               # clang 14: the compiler of the `fuzz` preset (scripts/fuzz.sh)
    libclang-rt-14-dev     # compiler-rt: libFuzzer's runtime (-fsanitize=fuzzer) and clang's ASan/UBSan
    libfuzzer-14-dev       # libFuzzer as a library (libFuzzer.a, for fuzzing outside clang's driver)
  )
  # Node.js + npm (the browser test's playwright-core, and rebuilding the report script): the
  # machine's own when it has one, else Debian's.
  command -v node > /dev/null || packages+=(nodejs npm)
fi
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
