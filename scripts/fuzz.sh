#!/usr/bin/env bash
# Fuzzes erythro's parsers of a user's file with libFuzzer (fuzz/: case, study and calibration
# TOML files, OFF and VTP meshes, CSV curves), under address + undefined-behaviour sanitizers and
# leak detection. Builds the `fuzz` preset (clang-14; scripts/install-deps.sh --test installs it),
# assembles each target's seed corpus from erythro's own files and outputs, runs each target for
# SECONDS, and prints a table (executions, exec/s, wall time, corpus size, crashes).
#   bash scripts/fuzz.sh                 # 30 s per target
#   bash scripts/fuzz.sh 600             # the longer run: 10 min per target
#   bash scripts/fuzz.sh 60 fuzz_off_mesh fuzz_vtp_mesh   # some targets only
# Exit 1 when a target found anything: a crash, an ASan/UBSan report, a leak, an input taking
# over 10 s (timeout) or over 2048 MB (out of memory), an exception other than erythro's
# refusals escaping the parser (fuzz/fuzz_input.hpp). The input is kept in
# build/fuzz/artifacts/<target>/; reproduce with `build/fuzz/<target> FILE`.
# The corpus (build/fuzz/corpus/<target>/) is kept between runs and grows; delete it to restart
# from the seeds. Environment: JOBS (build jobs, default nproc), ERYTHRO (the erythro binary
# that makes the seed outputs; default build/release/erythro when built, else build/fuzz/erythro).
set -euo pipefail
cd "$(dirname "$0")/.."
seconds="${1:-30}"
shift || true
all_targets=(fuzz_case_file fuzz_study_file fuzz_calibration_file fuzz_off_mesh fuzz_vtp_mesh fuzz_csv_curve)
if (($#)); then targets=("$@"); else targets=("${all_targets[@]}"); fi
preset="${PRESET:-fuzz}"  # fuzz (-O1 -g), or fuzz-ci (-O0: half the build time, for CI's short run)
build=build/$preset

cmake --preset "$preset" > /dev/null
cmake --build --preset "$preset" -j "${JOBS:-$(nproc)}"

# --- Seeds: the shipped files, a few quick runs' outputs, the hand-written cases in fuzz/seeds/.
erythro="${ERYTHRO:-}"
if [[ -z "$erythro" ]]; then
  if [[ -x build/release/erythro ]]; then erythro=build/release/erythro; else erythro=$build/erythro; fi
fi
outputs=$build/seed-outputs
if [[ ! -f $outputs/done ]]; then
  echo "fuzz: making seed outputs with $erythro"
  rm -rf "$outputs" && mkdir -p "$outputs"
  # An ASan build of erythro (build/fuzz/erythro) reports fontconfig's caches at exit (tests/lsan.supp).
  run() { LSAN_OPTIONS="suppressions=$PWD/tests/lsan.supp" timeout 300 "$erythro" "$@" > /dev/null 2> "$outputs/last-run.log" || echo "fuzz: (seed run failed: erythro $*)"; }
  run mesh --n 42 --radius 3.3um --out "$outputs/sphere-42.off"
  run mesh --n 92 --radius 3.91um --out "$outputs/sphere-92.off"
  run mesh --n 122 --radius 3.91um --out "$outputs/sphere-122.off"
  run mesh --n 42 --radius 3.3um --out "$outputs/sphere-42.vtp"
  run mesh --dim 2 --n 24 --radius 3.3um --out "$outputs/ring-24.vtp"
  run rest --preset T3.3 --n 122 --quiet --out "$outputs/rest-3d"
  run rest --preset T4.1-2D --n 60 --quiet --out "$outputs/rest-2d"
  run indent --preset T4.1-2D --n 60 --depth-max 40nm --depth-step 20nm --quiet --out "$outputs/indent-2d"
  touch "$outputs/done"
fi
# The seed files of one kind: the shipped files and the outputs (each under 1 MiB).
seed_files() {  # KIND -> file names, one a line
  local -a roots=(studies calibrations data docs "$outputs")
  case "$1" in
    toml) find "${roots[@]}" -name '*.toml' -size -1024k ;;
    off) find "${roots[@]}" -name '*.off' -size -1024k ;;
    vtp) find "${roots[@]}" -name '*.vtp' -size -1024k ;;
    csv) find "${roots[@]}" -name '*.csv' -size -1024k ;;
  esac
}
kind_of() {
  case "$1" in
    fuzz_case_file | fuzz_study_file | fuzz_calibration_file) echo toml ;;
    fuzz_off_mesh) echo off ;;
    fuzz_vtp_mesh) echo vtp ;;
    fuzz_csv_curve) echo csv ;;
    *) echo "fuzz: unknown target $1 (targets: ${all_targets[*]})" >&2; exit 2 ;;
  esac
}

# --- Runs.
# allocator_may_return_null + max_allocation_size_mb: an allocation over 256 MB (for an input of at
# most 64 KiB: a count taken on trust) throws std::bad_alloc, which the targets report as a bug
# unless it is a known one (fuzz/fuzz_input.hpp), instead of aborting inside ASan or taking
# seconds to map; libFuzzer's own limits (-rss_limit_mb, -malloc_limit_mb) stay at 2048 MB.
export ASAN_OPTIONS="allocator_may_return_null=1:max_allocation_size_mb=256:detect_leaks=1:handle_abort=1"
export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1"
export LSAN_OPTIONS="suppressions=$PWD/tests/lsan.supp"
failed=0
rows=()
for t in "${targets[@]}"; do
  kind=$(kind_of "$t")
  corpus=$build/corpus/$t
  artifacts=$build/artifacts/$t
  mkdir -p "$corpus" "$artifacts"
  while IFS= read -r f; do
    cp "$f" "$corpus/seed-$(sha1sum < "$f" | cut -c1-16)"
  done < <(seed_files "$kind"; [[ -d fuzz/seeds/$t ]] && find "fuzz/seeds/$t" -type f)
  start_size=$(find "$corpus" -type f | wc -l)
  findings() { find "$artifacts" -type f \( -name 'crash-*' -o -name 'leak-*' -o -name 'timeout-*' -o -name 'oom-*' \) | wc -l; }
  findings_before=$(findings)
  slow_before=$(find "$artifacts" -type f -name 'slow-unit-*' | wc -l)
  extra=()
  # -max_len: 64 KiB for every file kind (the shipped TOML files are under 6 KiB; deep nesting,
  # once a stack overflow at ~7000 dotted key parts, is refused past 32 levels before toml++ runs).
  max_len=65536
  # hertz-fit prints its table and JSON for every input: libFuzzer keeps its own (and the
  # sanitizers') reports, the command's output is discarded.
  [[ $t == fuzz_csv_curve ]] && extra+=(-close_fd_mask=3)
  log=$build/logs/$t.log
  mkdir -p "$(dirname "$log")"
  echo "fuzz: $t for ${seconds} s ($start_size corpus files) ..."
  begin=$(date +%s.%N)
  rc=0
  "$build/$t" "$corpus" -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 -max_len="$max_len" \
    -detect_leaks=1 -print_final_stats=1 -dict="fuzz/dict/$kind.dict" -artifact_prefix="$artifacts/" \
    "${extra[@]}" > "$log" 2>&1 || rc=$?
  end=$(date +%s.%N)
  execs=$(sed -n 's/^stat::number_of_executed_units: *//p' "$log" | tail -1)
  rate=$(sed -n 's/^stat::average_exec_per_sec: *//p' "$log" | tail -1)
  found=$(($(findings) - findings_before))
  slow=$(($(find "$artifacts" -type f -name 'slow-unit-*' | wc -l) - slow_before))
  ((slow == 0)) || echo "fuzz: $t: $slow slow input(s) (over 10 s, not failing) in $artifacts/slow-unit-*"
  end_size=$(find "$corpus" -type f | wc -l)
  if ((rc != 0)) || grep -qE '^==[0-9]+==ERROR|^SUMMARY: (Address|UndefinedBehavior|Leak)Sanitizer|runtime error:' "$log"; then
    failed=1
    ((found > 0)) || found=1
    echo "fuzz: $t FAILED (exit $rc); log $log; artifacts in $artifacts/:"
    grep -E 'ERROR|SUMMARY|runtime error|escaped the parser|Test unit written|deadly signal|timeout|out-of-memory' "$log" | head -20 || true
  fi
  rows+=("$(printf '%-22s %10s %8s %8.1f %7s %7s %7s' "$t" "${execs:-?}" "${rate:-?}" "$(awk -v a="$begin" -v b="$end" 'BEGIN { print b - a }')" \
    "$start_size" "$end_size" "$found")")
done

printf '\n%-22s %10s %8s %8s %7s %7s %7s\n' target executions exec/s wall_s corpus0 corpus crashes
printf '%s\n' "${rows[@]}"
if ((failed)); then
  echo "fuzz: FAILED: see the logs in $build/logs/ and the inputs in $build/artifacts/"
  exit 1
fi
echo "fuzz: no crash, leak, timeout or out-of-memory in ${#targets[@]} targets x ${seconds} s"
