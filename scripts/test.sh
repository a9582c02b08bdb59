#!/usr/bin/env bash
# Installs the dependencies (if missing), builds, and runs erythro's whole test suite.
#   bash scripts/test.sh            # release build
#   PRESET=asan bash scripts/test.sh  # address + undefined-behaviour sanitizers (also: debug)
set -euo pipefail
cd "$(dirname "$0")/.."
preset="${PRESET:-release}"
bash scripts/install-deps.sh
cmake --preset "$preset"
cmake --build --preset "$preset" -j "$(nproc)"
ctest --preset "$preset" -j "$(nproc)"
