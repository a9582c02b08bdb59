#!/usr/bin/env bash
# The library's layers (docs/architecture.md): a file of one layer includes only headers of
# layers below it (or its own). Fails naming each include that breaks the order, and when a
# folder under src/ or include/erythro/ has no layer.
#   bash tests/architecture/layers_test.sh SOURCE_DIR
set -euo pipefail
src="$1"
# Lowest first; layers of one rank do not include each other.
declare -A rank=(
  [core]=0 [mesh]=1 [config]=2 [morphology]=3 [energy]=4
  [analysis]=5 [contact]=5 [minimize]=5 [io]=6 [report]=7 [scenario]=8 [study]=9 [apps]=10 [python]=11
)
status=0
check_file() {  # FILE LAYER
  local file="$1" layer="$2" dep
  while IFS= read -r dep; do
    [[ -z "$dep" ]] && continue
    if [[ -z "${rank[$dep]+x}" ]]; then
      echo "FAIL: $file includes erythro/$dep/, a folder with no layer"; status=1
    elif [[ "$dep" != "$layer" ]] && (( rank[$dep] >= rank[$layer] )); then
      echo "FAIL: $file ($layer, rank ${rank[$layer]}) includes erythro/$dep/ (rank ${rank[$dep]}): a layer may include only layers below it"
      status=1
    fi
  done < <(grep -ho '^#include "erythro/[a-z_]*/' "$file" | sed 's|#include "erythro/||; s|/$||' | sort -u)
}
count=0
for dir in "$src"/src/* "$src"/include/erythro/*; do
  [[ -d "$dir" ]] || continue
  layer=$(basename "$dir")
  if [[ -z "${rank[$layer]+x}" ]]; then echo "FAIL: $dir has no layer in $0"; status=1; continue; fi
  for f in "$dir"/*; do [[ -f "$f" ]] && { check_file "$f" "$layer"; count=$((count + 1)); }; done
done
for f in "$src"/apps/*; do [[ -f "$f" ]] && { check_file "$f" apps; count=$((count + 1)); }; done
# The Python module's sources: above the commands (it runs them through apps/run_cli.hpp).
for f in "$src"/python/src/*; do [[ -f "$f" ]] && { check_file "$f" python; count=$((count + 1)); }; done
(( count > 100 )) || { echo "FAIL: only $count files found under $src"; status=1; }
(( status == 0 )) && echo "ok: $count files, every include goes down the layers"
exit "$status"
