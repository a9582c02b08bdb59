#!/usr/bin/env bash
# The report script erythro embeds (web/dist/erythro-report.js, committed so that building
# erythro needs no npm) must be what web/src builds to with the locked packages: rebuilds it with
# esbuild into OUT_DIR and compares byte for byte.   bundle_test.sh WEB_DIR OUT_DIR
# Skipped (77) without web/node_modules unless ERYTHRO_REQUIRE_BROWSER=1.
set -uo pipefail
web=$1 out=$2
if [[ ! -x "$web/node_modules/.bin/esbuild" ]]; then
  [[ "${ERYTHRO_REQUIRE_BROWSER:-0}" == 1 ]] && { echo "FAIL: no $web/node_modules (cd web && npm ci)"; exit 1; }
  echo "SKIP: no $web/node_modules (cd web && npm ci)"; exit 77
fi
mkdir -p "$out"
(cd "$web" && npm run --silent build -- --outfile="$out/erythro-report.js" --log-level=warning) || { echo "FAIL: the bundle does not build"; exit 1; }
if cmp -s "$out/erythro-report.js" "$web/dist/erythro-report.js"; then
  echo "ok: web/dist/erythro-report.js is the build of web/src ($(wc -c < "$out/erythro-report.js") bytes)"
else
  echo "FAIL: web/dist/erythro-report.js differs from a build of web/src: run (cd web && npm run build) and commit it"; exit 1
fi
