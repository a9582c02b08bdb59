#!/usr/bin/env bash
# Installs the dependencies (if missing), builds, and runs erythro's whole test suite.
#   bash scripts/test.sh            # release build
#   PRESET=asan bash scripts/test.sh  # address + undefined-behaviour sanitizers (also: debug)
set -euo pipefail
cd "$(dirname "$0")/.."
preset="${PRESET:-release}"
bash scripts/install-deps.sh
# The browser test's packages (web/package-lock.json: playwright-core, esbuild, Chart.js, three.js).
if [[ ! -d web/node_modules ]]; then (cd web && npm ci --no-audit --no-fund --loglevel=error); fi
cmake --preset "$preset"
cmake --build --preset "$preset" -j "$(nproc)"
ctest --preset "$preset" -j "$(nproc)"
