#!/usr/bin/env bash
# Installs the dependencies (if missing), builds, and runs erythro's whole test suite.
#   bash scripts/test.sh            # release build
#   PRESET=asan bash scripts/test.sh  # address + undefined-behaviour sanitizers (also: debug)
set -euo pipefail
cd "$(dirname "$0")/.."
preset="${PRESET:-release}"
bash scripts/install-deps.sh --test
# The browser test's packages (web/package-lock.json: playwright-core, esbuild, Chart.js, three.js).
if [[ ! -d web/node_modules ]]; then (cd web && npm ci --no-audit --no-fund --loglevel=error); fi
# Every test target required: a missing test dependency fails here, not as a suite with no tests.
cmake --preset "$preset" -DERYTHRO_REQUIRE_TESTS=ON
cmake --build --preset "$preset" -j "$(nproc)"
ctest --preset "$preset" -j "$(nproc)" --no-tests=error
