# Shared by the study scripts (sourced): run a study's cases in parallel, then tabulate them.
# The sourcing script sets ERYTHRO, OUT, JOBS, TIMEOUT and defines `tabulate STUDY`.

# run_cases COMMAND STUDY < lines "label<TAB>erythro COMMAND arguments"
run_cases() {
  local command=$1 study=$2
  awk -F'\t' -v s="$study" 'NF == 2 { print s "-" $1 "\t" $2 }' > "$OUT/$study.cases"
  export ERYTHRO OUT TIMEOUT
  # shellcheck disable=SC2016
  tr '\n' '\0' < "$OUT/$study.cases" | xargs -0 -P "$JOBS" -I{} bash -c '
    command=$1; label=$(printf "%s" "$2" | cut -f1); args=$(printf "%s" "$2" | cut -f2)
    rm -rf "$OUT/runs/$label"
    # shellcheck disable=SC2086
    timeout "$TIMEOUT" "$ERYTHRO" "$command" $args --quiet --no-shapes --out "$OUT/runs/$label" > "$OUT/runs/$label.log" 2>&1 ||
      echo "exit $? (124: cut off after ${TIMEOUT} s)" >> "$OUT/runs/$label.log"
    echo "  $label: $(tail -n 2 "$OUT/runs/$label.log" | head -n 1)"' _ "$command" {}
  tabulate "$study"
}

# for_each_run STUDY TSV ROW_FN: for every case of STUDY, ROW_FN LABEL SUMMARY CURVE appends its
# row to TSV; a case without a summary.json gets a FAILED row with the first error of its log.
for_each_run() {
  local study=$1 tsv=$2 row=$3
  while IFS=$'\t' read -r label _; do
    local s=$OUT/runs/$label/summary.json c=$OUT/runs/$label/curve.csv
    if [[ ! -f $s ]]; then printf '%s\tFAILED: %s\n' "$label" "$(grep -m1 'invalid\|error\|exit' "$OUT/runs/$label.log" || true)" >> "$tsv"; continue; fi
    "$row" "$label" "$s" "$c" >> "$tsv"
  done < "$OUT/$study.cases"
  echo "$study: $tsv"
}

# main STUDIES... : `tabulate STUDY...` rebuilds tables; otherwise runs each study_<name> (all = $ALL_STUDIES).
main() {
  if [[ ${1:-} == tabulate ]]; then
    shift
    for s in "$@"; do tabulate "$s"; done
    return 0
  fi
  local studies=${*:-all}
  [[ $studies == all ]] && studies=$ALL_STUDIES
  for s in $studies; do
    declare -F "study_$s" > /dev/null || { echo "unknown study '$s'; one of: $ALL_STUDIES all" >&2; exit 2; }
    echo "== $s"
    "study_$s"
  done
}
