#!/usr/bin/env bash
# Executes every example notebook (examples/*.ipynb) with Jupyter (Debian jupyter-nbconvert,
# python3-ipykernel, python3-matplotlib) against the built Python package, and checks each saved
# its figure. Fails on any cell error (nbconvert exits non-zero) or a missing figure.
#   bash tests/examples/notebooks_test.sh SOURCE_DIR PYTHON_DIR CLI OUT_DIR
set -euo pipefail
src="$1" pydir="$2" cli="$3" out="$4"
rm -rf "$out"
mkdir -p "$out"
export PYTHONPATH="$pydir" ERYTHRO_CLI="$cli" ERYTHRO_EXAMPLES_OUT="$out" ERYTHRO_SOURCE_DIR="$src" MPLBACKEND=Agg
declare -A figure=([01_rest_evans_fung]=rest_evans_fung.png [02_afm_indentation]=afm_indentation.png
                   [03_stretch_dao]=stretch_dao.png [04_sweep]=sweep.png [05_measured_curve]=measured_curve.png)
status=0 count=0
for nb in "$src"/examples/*.ipynb; do
  name=$(basename "$nb" .ipynb)
  count=$((count + 1))
  if ! (cd "$out" && jupyter nbconvert --to notebook --execute --ExecutePreprocessor.timeout=600 \
          --output-dir "$out" --output "$name.executed" "$nb" > "$out/$name.log" 2>&1); then
    echo "FAIL: $name did not execute:"; tail -30 "$out/$name.log"; status=1; continue
  fi
  fig="${figure[$name]:-}"
  if [[ -z "$fig" ]]; then echo "FAIL: $name has no figure listed in $0"; status=1; continue; fi
  if [[ ! -s "$out/$fig" ]]; then echo "FAIL: $name did not save $fig"; status=1; continue; fi
  echo "ok: $name -> $out/$fig"
done
(( count == ${#figure[@]} )) || { echo "FAIL: $count notebooks, ${#figure[@]} listed"; status=1; }
exit "$status"
