#!/usr/bin/env bash
# Regenerates the resting-shape figures of the README from erythro runs.
#   ERYTHRO=build/release/erythro OUT=out/figures bash docs/figures/make-rest-figures.sh
set -euo pipefail
cd "$(dirname "$0")/../.."
ERYTHRO="${ERYTHRO:-build/release/erythro}"
OUT="${OUT:-out/figures}"
mkdir -p "$OUT"
"$ERYTHRO" rest --preset T3.2 --n 400 --quiet --out "$OUT/T3.2-400" > /dev/null
"$ERYTHRO" rest --preset T3.3 --refine 1 --quiet --out "$OUT/T3.3-482-1922" > /dev/null
"$ERYTHRO" rest --preset T4.1-2D --quiet --out "$OUT/T4.1-2D" > /dev/null || true
"$ERYTHRO" rest --preset T4.1-3D --n 482 --refine 1 --quiet --out "$OUT/T4.1-3D-482-1922" > /dev/null || true
"$ERYTHRO" compare-profiles "$OUT/T3.2-400" "$OUT/T3.3-482-1922" --title "Resting shape, Ch. 3 presets: 2D (T3.2, N=400) and 3D (T3.3, 482->1922)" \
  --out docs/figures/rest-ch3-2d-vs-3d.svg
"$ERYTHRO" compare-profiles "$OUT/T4.1-2D" "$OUT/T4.1-3D-482-1922" --title "Resting shape, Table 4.1 presets: 2D (N=400) and 3D (482->1922)" \
  --out docs/figures/rest-t41-2d-vs-3d.svg
"$ERYTHRO" rest --case docs/studies/t33-kL-x10.toml --quiet --out "$OUT/T3.3-kL-x10" > /dev/null
"$ERYTHRO" compare-profiles "$OUT/T3.3-482-1922" "$OUT/T3.3-kL-x10" --title "3D T3.3 as printed vs k_L x10 (482->1922)" \
  --labels "T3.3 as printed,T3.3 with k_L x10" \
  --out docs/figures/rest-t33-vs-kL-x10.svg
