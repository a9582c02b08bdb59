#!/usr/bin/env bash
# bench_compare.sh: wall-time and result comparison of two erythro binaries.
#
# Usage:
#   scripts/bench_compare.sh BASE_BIN NEW_BIN [REPEATS] [OUTDIR]
#   scripts/bench_compare.sh --compare OUTDIR     (reprint the tables of an earlier run)
#   scripts/bench_compare.sh --list               (print the workloads and their command lines)
#
# Every workload runs with both binaries interleaved (base, new, base, new, ... REPEATS
# times each; default 3), each run in its own output directory OUTDIR/runs/WORKLOAD/SIDE.REP
# (OUTDIR defaults to a fresh mktemp -d under ${TMPDIR:-/tmp}). Per run it records the wall
# seconds (date +%s.%N around the process) and the exit code in OUTDIR/results.tsv, keeps
# stdout.log/stderr.log and copies every summary.json the run wrote (validate writes one per
# case as well) to OUTDIR/summaries/WORKLOAD/SIDE.REP/ (same relative paths). The run's own
# output directory is deleted afterwards unless KEEP_OUTPUT=1.
#
# At the end (and with --compare OUTDIR) it prints two markdown tables:
#   1. timing:  workload | base median s | new median s | ratio base/new | exit codes
#      (ratio > 1: the new binary is faster; exit codes in run order, T = timed out; a median
#      over runs with a timeout is shown as ">=")
#   2. results: the numeric fields of the summary.json files, base.1 against new.1: how many
#      fields, the largest relative difference |a-b|/max(|a|,|b|) and its field, the largest
#      one over the counters (iterations, evaluations, ...) apart, the count of non-numeric
#      fields (strings, booleans, missing keys) that differ, and the largest relative
#      difference between the repeats of one binary (0 when the runs are deterministic).
#      Timing fields (keys matching IGNORE_KEYS, default "wall") are left out; the run's own
#      output path inside strings is normalised.
#
# Environment:
#   WORKLOADS   space- or comma-separated workload names to run (default: all the default
#               ones; a FULL-only workload named here runs without FULL=1). --list shows them.
#   FULL=1      also the slow workloads: rest-7682-lbfgs, rest-30722-lbfgs, shape-e3-7682,
#               stretch-1922, indent-1922, validate.
#   TIMEOUT     per-run timeout in seconds (default 300); a run past it is killed and recorded
#               as T (exit code 124). validate passes it on as its per-case --timeout, and the
#               whole validate run gets VALIDATE_TIMEOUT (default 7200) instead.
#   VALIDATE_JOBS   validate --jobs (default 1, so that base and new time alike).
#   KEEP_OUTPUT=1   keep every run's full output directory.
#   IGNORE_KEYS     python regex on the JSON key of fields left out of the results table
#               (default "wall").
#   REL_TOL     relative difference above which a numeric field counts as differing (1e-9).
#
# Run it niced when the machine is shared, e.g. nice -n 10 scripts/bench_compare.sh A B 3.
# Needs bash, coreutils (timeout, mktemp), python3.
set -euo pipefail

# ---------------------------------------------------------------------------------------
# Workloads: name, FULL-only (0/1), then the erythro arguments (no spaces inside one).
# Only options of the landed CLI (7cf745a) are used, so that an old base binary runs them.
WL_ORDER=()
declare -A WL_ARGS=() WL_FULL=()
add_wl() {
  local name=$1 full=$2
  shift 2
  WL_ORDER+=("$name")
  WL_FULL[$name]=$full
  WL_ARGS[$name]="$*"
}
add_wl rest-482-lbfgs    0 rest --preset T3.3 --n 482 --start sphere --minimizer lbfgs --quiet
add_wl rest-482-newton   0 rest --preset T3.3 --n 482 --start sphere --minimizer newton --quiet
add_wl rest-1922-lbfgs   0 rest --preset T3.3 --n 1922 --start sphere --minimizer lbfgs --quiet
add_wl rest-1922-newton  0 rest --preset T3.3 --n 1922 --start sphere --minimizer newton --quiet
add_wl rest-7682-lbfgs   1 rest --preset T3.3 --n 7682 --start sphere --minimizer lbfgs --quiet
add_wl rest-30722-lbfgs  1 rest --preset T3.3 --n 30722 --start sphere --minimizer lbfgs --quiet
add_wl shape-e3-7682     1 shape --preset T7.1-3D --stage echinocyte-III --n 7682 --quiet
add_wl stretch-482       0 stretch --preset T6.1 --start-preset T3.3 --n 482 --quiet
add_wl stretch-1922      1 stretch --preset T6.1 --start-preset T3.3 --n 1922 --quiet
# 200 nm in 10 nm steps: the contact depth 0 and 20 indentation depths.
add_wl indent-482        0 indent --preset T4.1-3D --n 482 --depth-max 200nm --depth-step 10nm --quiet
add_wl indent-1922       1 indent --preset T4.1-3D --n 1922 --depth-max 200nm --depth-step 10nm --quiet
add_wl validate          1 validate --jobs "${VALIDATE_JOBS:-1}" --timeout "${TIMEOUT:-300}" --quiet

usage() {
  sed -n '2,/^set -euo/p' "$0" | sed -e '$d' -e 's/^# \{0,1\}//'
}

# ---------------------------------------------------------------------------------------
# Report: timing table from results.tsv, results table from the saved summaries.
report() {
  local outdir=$1
  [[ -f "$outdir/results.tsv" ]] || { echo "bench_compare: no $outdir/results.tsv" >&2; exit 2; }
  IGNORE_KEYS="${IGNORE_KEYS:-wall}" REL_TOL="${REL_TOL:-1e-9}" python3 - "$outdir" <<'PY'
import csv, json, math, os, re, statistics, sys
from collections import OrderedDict, defaultdict

outdir = sys.argv[1]
ignore = re.compile(os.environ.get("IGNORE_KEYS", "wall"))
rel_tol = float(os.environ.get("REL_TOL", "1e-9"))
counter_key = re.compile(r"(iterations|evaluations|escapes|steps|restarts|count)$")

runs = OrderedDict()  # workload -> side -> list of (rep, seconds, rc, status, outpath)
with open(os.path.join(outdir, "results.tsv")) as f:
    for row in csv.DictReader(f, delimiter="\t"):
        runs.setdefault(row["workload"], {"base": [], "new": []})[row["side"]].append(row)

def med(rows):
    if not rows:
        return "-"
    s = statistics.median(float(r["seconds"]) for r in rows)
    timed_out = any(r["status"] == "timeout" for r in rows)
    return (">=" if timed_out else "") + f"{s:.3f}"

def codes(rows):
    return ",".join("T" if r["status"] == "timeout" else r["rc"] for r in rows) or "-"

print("| workload | base median s | new median s | ratio base/new | exit codes (base / new) |")
print("|---|---:|---:|---:|---|")
for wl, sides in runs.items():
    b, n = sides["base"], sides["new"]
    ratio = "-"
    if b and n:
        mb = statistics.median(float(r["seconds"]) for r in b)
        mn = statistics.median(float(r["seconds"]) for r in n)
        if mn > 0:
            ratio = f"{mb / mn:.3f}"
    print(f"| {wl} | {med(b)} | {med(n)} | {ratio} | {codes(b)} / {codes(n)} |")

# ---- results: numeric fields of the summary.json files
def flatten(obj, prefix, out):
    if isinstance(obj, dict):
        for k, v in obj.items():
            flatten(v, f"{prefix}.{k}" if prefix and not prefix.endswith(":") else f"{prefix}{k}", out)
    elif isinstance(obj, list):
        for i, v in enumerate(obj):
            flatten(v, f"{prefix}[{i}]", out)
    else:
        out[prefix] = obj

def load(wl, side, rep, outpath):
    d = os.path.join(outdir, "summaries", wl, f"{side}.{rep}")
    flat = {}
    if not os.path.isdir(d):
        return None
    found = False
    for root, _, files in os.walk(d):
        for fn in sorted(files):
            if fn != "summary.json":
                continue
            rel = os.path.relpath(os.path.join(root, fn), d)
            try:
                with open(os.path.join(root, fn)) as f:
                    data = json.load(f)
            except (OSError, ValueError) as e:
                flat[f"{rel}:<unreadable>"] = str(e)
                continue
            found = True
            flatten(data, rel + ":", flat)
    if not found:
        return None
    # leave out timing keys; normalise the run's own output path inside strings
    res = {}
    for k, v in flat.items():
        last = re.split(r"[.:]", re.sub(r"\[\d+\]$", "", k))[-1]
        if ignore.search(last):
            continue
        if isinstance(v, str) and outpath:
            v = v.replace(outpath, "<OUT>")
        res[k] = v
    return res

def is_num(v):
    return isinstance(v, (int, float)) and not isinstance(v, bool)

def rel(a, b):
    if a == b:
        return 0.0
    if isinstance(a, float) and isinstance(b, float) and math.isnan(a) and math.isnan(b):
        return 0.0
    d = max(abs(a), abs(b))
    return abs(a - b) / d if d > 0 else 0.0

def diff(x, y):
    """(n numeric, max rel, worst key, max rel counters, worst counter, n > tol, n other mismatches)"""
    keys = set(x) | set(y)
    n = 0; worst = (0.0, "-"); worst_c = (0.0, "-"); over = 0; other = 0
    for k in sorted(keys):
        if k not in x or k not in y:
            other += 1
            continue
        a, b = x[k], y[k]
        if is_num(a) and is_num(b):
            n += 1
            r = rel(float(a), float(b))
            if isinstance(r, float) and math.isnan(r):
                r = math.inf
            if r > rel_tol:
                over += 1
            last = re.split(r"[.:]", re.sub(r"\[\d+\]$", "", k))[-1]
            if counter_key.search(last):
                if r > worst_c[0]:
                    worst_c = (r, k)
            elif r > worst[0]:
                worst = (r, k)
        elif a != b:
            other += 1
    return n, worst[0], worst[1], worst_c[0], worst_c[1], over, other

print()
print(f"| workload | numeric fields | max rel diff base/new | field | max rel diff counters | field | fields > {rel_tol:g} | other mismatches | repeat spread base / new |")
print("|---|---:|---:|---|---:|---|---:|---:|---|")
for wl, sides in runs.items():
    loaded = {s: [(r["rep"], load(wl, s, r["rep"], r.get("outpath", ""))) for r in sides[s]] for s in ("base", "new")}
    b = next((v for _, v in loaded["base"] if v is not None), None)
    n = next((v for _, v in loaded["new"] if v is not None), None)
    def spread(side):
        vals = [v for _, v in loaded[side] if v is not None]
        if len(vals) < 2:
            return "-"
        return f"{max(max(diff(vals[0], v)[1], diff(vals[0], v)[3]) for v in vals[1:]):.2e}"
    if b is None or n is None:
        print(f"| {wl} | - | no summary.json ({'base' if b is None else ''}{' ' if b is None and n is None else ''}{'new' if n is None else ''}) | - | - | - | - | - | {spread('base')} / {spread('new')} |")
        continue
    cnt, m, mk, mc, mck, over, other = diff(b, n)
    print(f"| {wl} | {cnt} | {m:.2e} | {mk} | {mc:.2e} | {mck} | {over} | {other} | {spread('base')} / {spread('new')} |")
PY
}

list_workloads() {
  local wl
  for wl in "${WL_ORDER[@]}"; do
    printf '%-18s %-8s erythro %s\n' "$wl" "$([[ ${WL_FULL[$wl]} == 1 ]] && echo 'FULL=1' || echo 'default')" "${WL_ARGS[$wl]}"
  done
}

# ---------------------------------------------------------------------------------------
case "${1:-}" in
  -h|--help) usage; exit 0 ;;
  --list) list_workloads; exit 0 ;;
  --compare)
    [[ $# -eq 2 ]] || { usage >&2; exit 2; }
    report "$2"; exit 0 ;;
esac

if [[ $# -lt 2 || $# -gt 4 ]]; then
  usage >&2
  exit 2
fi

BASE_BIN=$(realpath -e "$1")
NEW_BIN=$(realpath -e "$2")
REPEATS=${3:-3}
[[ "$REPEATS" =~ ^[1-9][0-9]*$ ]] || { echo "bench_compare: REPEATS must be a positive integer, not '$REPEATS'" >&2; exit 2; }
for b in "$BASE_BIN" "$NEW_BIN"; do
  [[ -x "$b" ]] || { echo "bench_compare: $b is not executable" >&2; exit 2; }
done
if [[ $# -ge 4 ]]; then
  OUTDIR=$4
  mkdir -p "$OUTDIR"
else
  OUTDIR=$(mktemp -d "${TMPDIR:-/tmp}/bench_compare.XXXXXX")
fi
OUTDIR=$(realpath -e "$OUTDIR")
TIMEOUT=${TIMEOUT:-300}
VALIDATE_TIMEOUT=${VALIDATE_TIMEOUT:-7200}
FULL=${FULL:-0}

# the selected workloads, in the order of the list
SELECTED=()
if [[ -n "${WORKLOADS:-}" ]]; then
  for w in ${WORKLOADS//,/ }; do
    [[ -n "${WL_ARGS[$w]+x}" ]] || { echo "bench_compare: unknown workload '$w'; known:" >&2; list_workloads >&2; exit 2; }
  done
  for wl in "${WL_ORDER[@]}"; do
    for w in ${WORKLOADS//,/ }; do
      if [[ "$w" == "$wl" ]]; then
        SELECTED+=("$wl")
        break
      fi
    done
  done
else
  for wl in "${WL_ORDER[@]}"; do
    if [[ "${WL_FULL[$wl]}" == 0 || "$FULL" == 1 ]]; then SELECTED+=("$wl"); fi
  done
fi

RESULTS="$OUTDIR/results.tsv"
if [[ -f "$RESULTS" ]]; then mv "$RESULTS" "$RESULTS.$(date +%Y%m%d%H%M%S).old"; fi
printf 'workload\tside\trep\tseconds\trc\tstatus\toutpath\n' >"$RESULTS"
{
  echo "base: $BASE_BIN"
  echo "new:  $NEW_BIN"
  echo "repeats: $REPEATS  timeout: $TIMEOUT s  started: $(date -Is)  host: $(hostname)  nice: $(nice)"
  for wl in "${SELECTED[@]}"; do echo "$wl: erythro ${WL_ARGS[$wl]}"; done
} >"$OUTDIR/meta.txt"

echo "bench_compare: base $BASE_BIN, new $NEW_BIN, $REPEATS repeat(s), output in $OUTDIR" >&2

run_one() {  # workload side rep binary
  local wl=$1 side=$2 rep=$3 bin=$4
  local rundir="$OUTDIR/runs/$wl/$side.$rep"
  local out="$rundir/out"
  local limit=$TIMEOUT
  if [[ "$wl" == validate ]]; then limit=$VALIDATE_TIMEOUT; fi
  rm -rf "$rundir"
  mkdir -p "$rundir"
  local -a args
  read -r -a args <<<"${WL_ARGS[$wl]}"
  local rc=0 t0 t1
  t0=$(date +%s.%N)
  (cd "$rundir" && exec timeout --kill-after=10 "$limit" "$bin" "${args[@]}" --out "$out") \
    >"$rundir/stdout.log" 2>"$rundir/stderr.log" || rc=$?
  t1=$(date +%s.%N)
  local secs status=ok
  secs=$(awk -v a="$t0" -v b="$t1" 'BEGIN { printf "%.3f", b - a }')
  if [[ $rc -eq 124 || $rc -eq 137 ]]; then
    status=timeout
  elif [[ $rc -ne 0 ]]; then
    status=fail
  fi
  # keep the summaries (same relative paths), then drop the bulky output
  if [[ -d "$out" ]]; then
    local dest="$OUTDIR/summaries/$wl/$side.$rep"
    rm -rf "$dest"
    mkdir -p "$dest"
    (cd "$out" && find . -name summary.json -type f -print0 | xargs -0 -r cp --parents -t "$dest")
    if [[ "${KEEP_OUTPUT:-0}" != 1 ]]; then rm -rf "$out"; fi
  fi
  printf '%s\t%s\t%s\t%s\t%s\t%s\t%s\n' "$wl" "$side" "$rep" "$secs" "$rc" "$status" "$out" >>"$RESULTS"
  printf 'bench_compare: %-18s %-4s %2d  %9s s  rc %s%s\n' "$wl" "$side" "$rep" "$secs" "$rc" \
    "$([[ $status == timeout ]] && echo ' (timeout)')" >&2
}

for wl in "${SELECTED[@]}"; do
  for ((rep = 1; rep <= REPEATS; rep++)); do
    run_one "$wl" base "$rep" "$BASE_BIN"
    run_one "$wl" new "$rep" "$NEW_BIN"
  done
done

echo >&2
report "$OUTDIR" | tee "$OUTDIR/report.md"
echo >&2
echo "bench_compare: report in $OUTDIR/report.md (reprint: $0 --compare $OUTDIR)" >&2
