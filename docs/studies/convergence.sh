#!/usr/bin/env bash
# Mesh-convergence study (docs/studies/convergence.md): run the study files of
# docs/studies/convergence/ (or the trial files), export each database as CSV and analyse them.
#
#   bash docs/studies/convergence.sh [trial | full | NAME ...]     # default: full
#     NAME: a study file's stem in docs/studies/convergence/ (rest-3d, indent-2d, ...)
#   ERYTHRO  erythro binary (default build/release/erythro)
#   OUT      working folder: study copies, databases, runs, CSVs, analysis (default out/convergence)
#   JOBS     concurrent cases per sweep (default 1)
#   MODES    coefficient modes to run (default "literal moduli"); "literal" alone drops the
#            `coefficients` key (a binary without the moduli mode refuses the key)
#   ANALYSE_ONLY=1  skip the sweeps, re-export and re-analyse what the databases hold
#   MAX_CASES  "NAME=K ..." runs only the first K cases of study NAME now (erythro sweep
#            --max-cases); a later run without it computes the rest (e.g. the N = 30722 cases that
#            wait for the solver work of the performance issue): MAX_CASES="stretch-3d=6 shape-3d=6"
#
# Every sweep resumes: a rerun computes only the cases its database does not hold. The databases
# sit beside the copies in $OUT/studies, so nothing is written into the source tree.
set -euo pipefail
here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
ERYTHRO=${ERYTHRO:-build/release/erythro}
OUT=${OUT:-out/convergence}
JOBS=${JOBS:-1}
MODES=${MODES:-literal moduli}
MAX_CASES=${MAX_CASES:-}
ANALYSE_ONLY=${ANALYSE_ONLY:-0}
FULL="rest-3d indent-3d stretch-3d shape-3d shape-3d-echinocyte-I rest-2d indent-2d shape-2d"
TRIAL="rest-3d indent-3d rest-2d indent-2d"

what=${1:-full}
case $what in
  full) dir=$here/convergence; names=$FULL; tag=full ;;
  trial) dir=$here/convergence/trial; names=$TRIAL; tag=trial ;;
  *) dir=$here/convergence; names=$*; tag=selected ;;
esac
mkdir -p "$OUT/$tag/studies" "$OUT/$tag/csv"

# The study file with its `coefficients` values cut to MODES (grid: the list set to MODES; zip:
# the cases of other modes dropped from every list); with MODES = literal the key is removed
# (a binary without the moduli mode refuses it; literal is its only behaviour).
prepare() {
  python3 - "$1" "$2.tmp" "$MODES" <<'PY'
import sys, tomllib
src, dst, modes = sys.argv[1], sys.argv[2], sys.argv[3].split()
text = open(src).read()
spec = tomllib.loads(text)
vary = spec["vary"]
zip_ = spec["study"].get("combine", "grid") == "zip"
if "coefficients" in vary:
    keep = [i for i, m in enumerate(vary["coefficients"]) if m in modes] if zip_ else None
    if zip_ and not keep:
        sys.exit(f"{src}: no case of the modes {modes}")
    out = []
    for k, v in vary.items():
        if zip_:
            v = [v[i] for i in keep]
        if k == "coefficients":
            if modes == ["literal"]:
                continue
            if not zip_:
                v = modes
        items = ", ".join(f'"{x}"' if isinstance(x, str) else str(x) for x in v)
        out.append(f'"{k}" = [{items}]' if "." in k else f"{k} = [{items}]")
    text = text[: text.index("[vary]")] + "[vary]\n" + "\n".join(out) + "\n"  # [vary] is the last table
open(dst, "w").write(text)
PY
  # keep an unchanged copy as it is (a rerun resumes from its database)
  if [[ -f $2 ]] && cmp -s "$2" "$2.tmp"; then rm "$2.tmp"; else mv "$2.tmp" "$2"; fi
}

csvs=()
for name in $names; do
  src=$dir/$name.toml
  [[ -f $src ]] || { echo "no study file $src" >&2; exit 2; }
  dst=$OUT/$tag/studies/$name.toml
  prepare "$src" "$dst"
  if [[ $ANALYSE_ONLY != 1 ]]; then
    if ! listing=$("$ERYTHRO" sweep "$dst" --list); then
      echo "$ERYTHRO refuses $dst (above); a binary without the moduli mode needs MODES=literal" >&2
      exit 2
    fi
    echo "== $name ($(tail -n +2 <<< "$listing" | grep -c .) cases, --jobs $JOBS)"
    start=$(date +%s)
    rc=0
    limit=()
    for item in $MAX_CASES; do [[ ${item%%=*} == "$name" ]] && limit=(--max-cases "${item#*=}"); done
    "$ERYTHRO" sweep "$dst" --jobs "$JOBS" --quiet "${limit[@]}" > "$OUT/$tag/$name.sweep.json" || rc=$?
    (( rc == 0 || rc == 3 )) || { echo "sweep of $dst failed (exit $rc)" >&2; exit "$rc"; }  # 3: not all ok
    echo "   $(( $(date +%s) - start )) s$( (( rc == 3 )) && echo ', some cases not ok')"
  fi
  study=$(sed -n 's/^name *= *"\(.*\)"/\1/p' "$dst" | head -n 1)
  "$ERYTHRO" results "$dst" --csv "$OUT/$tag/csv/${study:-$name}.csv"
  csvs+=("$OUT/$tag/csv/${study:-$name}.csv")
done
modes_csv=$(echo "$MODES" | tr ' ' ',')
python3 "$here/convergence.py" --out "$OUT/$tag/analysis" --modes "literal,moduli" \
  --title "Mesh convergence ($tag; modes run: $modes_csv)" "${csvs[@]}"
