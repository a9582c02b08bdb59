#!/usr/bin/env bash
# thread_speedup.sh: the threaded speedup of one energy + gradient evaluation (issue 17), each
# measurement beside a reading of what the machine's cores gave at that moment.
#
# Usage:
#   scripts/thread_speedup.sh [BENCH_BIN] [ROUNDS]
#     BENCH_BIN  erythro_bench (default build/release/erythro_bench)
#     ROUNDS     rounds (default 3)
#
# Each round, back to back:
#   1. the machine: BM_EnergyGradient at N = 7682 on one thread, alone, then two such processes at
#      once. "side by side" = the time alone / the mean time of the two at once: 1.0 when the two
#      vCPUs run like two cores, ~0.5-0.65 when they behave like the two hardware threads of one
#      core (seen on this VM kind).
#   2. for each N in NS (default "7682 30722"): PAIRS (default 10) pairs of short runs of
#      BM_EnergyGradient, 1 thread then 2 threads (MIN_TIME seconds each, default 0.2), and the
#      ratio within each pair: a pair's two runs meet the same load on a shared host, whose speed
#      can change 2x within seconds. Printed: the medians, the median of the pairs' ratios and
#      their range.
# The evaluation's results are identical for any thread count (tested by
# ElementSchedule.EveryTermGivesBitIdenticalEnergyAndGradientForAnyThreadCount); this only times.
# Prints a markdown table; every run's time goes to OUTDIR/times.tsv (OUTDIR: default a fresh
# mktemp -d; an earlier times.tsv there is replaced).
# Environment: NS, PAIRS, MIN_TIME, OUTDIR (above).
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
bench="${1:-$root/build/release/erythro_bench}"
rounds="${2:-3}"
ns="${NS:-7682 30722}"
pairs="${PAIRS:-10}"
min_time="${MIN_TIME:-0.2}"
[[ -x "$bench" ]] || { echo "thread_speedup.sh: no benchmark binary at $bench (build the release preset first)" >&2; exit 2; }
[[ "$rounds" =~ ^[1-9][0-9]*$ ]] || { echo "thread_speedup.sh: ROUNDS = $rounds: a whole number >= 1" >&2; exit 2; }
[[ "$pairs" =~ ^[1-9][0-9]*$ ]] || { echo "thread_speedup.sh: PAIRS = $pairs: a whole number >= 1" >&2; exit 2; }
[[ "$min_time" =~ ^[0-9]*\.?[0-9]+$ ]] || { echo "thread_speedup.sh: MIN_TIME = $min_time: seconds, a positive number" >&2; exit 2; }
for n in $ns; do
  [[ "$n" =~ ^(482|1922|7682|30722)$ ]] || { echo "thread_speedup.sh: NS entry $n: one of 482 1922 7682 30722 (BM_EnergyGradient's sizes)" >&2; exit 2; }
done
out="${OUTDIR:-$(mktemp -d "${TMPDIR:-/tmp}/thread_speedup.XXXXXX")}"
mkdir -p "$out"
: > "$out/times.tsv"  # this run's times only

# The time (us) of one run of the benchmark named by the regex $1, from Google Benchmark's JSON.
one() {
  "$bench" --benchmark_filter="$1" --benchmark_min_time="$min_time" --benchmark_format=json 2>/dev/null |
    /usr/bin/python3 -c 'import json, sys; print(json.load(sys.stdin)["benchmarks"][0]["real_time"])'
}
solo='BM_EnergyGradient/n:7682/threads:1$'

summarise() {  # round, N, alone, two-at-once: one table row from times.tsv
  /usr/bin/python3 - "$out/times.tsv" "$@" <<'PY'
import statistics, sys
path, r, n, alone, pair = sys.argv[1], sys.argv[2], sys.argv[3], float(sys.argv[4]), float(sys.argv[5])
rows = [line.split("\t") for line in open(path).read().splitlines()]
rows = [(float(a), float(b)) for rr, nn, _, a, b in rows if rr == r and nn == n]
ratios = sorted(a / b for a, b in rows)
t1 = statistics.median(a for a, _ in rows)
t2 = statistics.median(b for _, b in rows)
print(f"| {r} | {alone:.0f} | {pair:.0f} | {alone / pair:.2f} | {n} | {t1:.0f} | {t2:.0f} | "
      f"{statistics.median(ratios):.2f} | {ratios[0]:.2f}-{ratios[-1]:.2f} |")
PY
}

echo "| round | alone (us) | two at once (us) | side by side | N | 1 thread, median (us) | 2 threads, median (us) | speedup, median of $pairs pairs | range |"
echo "|---:|---:|---:|---:|---:|---:|---:|---:|---|"
for ((r = 1; r <= rounds; ++r)); do
  alone=$(one "$solo")
  one "$solo" > "$out/pair.$r" &
  other=$(one "$solo")
  wait
  pair=$(/usr/bin/python3 -c "print(($other + $(cat "$out/pair.$r")) / 2)")
  for n in $ns; do
    for ((k = 1; k <= pairs; ++k)); do
      t1=$(one "BM_EnergyGradient/n:$n/threads:1\$")
      t2=$(one "BM_EnergyGradient/n:$n/threads:2\$")
      printf '%s\t%s\t%s\t%s\t%s\n' "$r" "$n" "$k" "$t1" "$t2" >> "$out/times.tsv"
    done
    summarise "$r" "$n" "$alone" "$pair"
  done
done
echo "(times: $out/times.tsv)"
