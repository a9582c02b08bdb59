#!/usr/bin/env bash
# Every shipped study file (studies/*.toml) and calibration file (calibrations/*.toml) is read and
# checked by erythro itself: options of the scenario, units, ranges, bounds, targets. `--list`
# runs nothing. A broken copy of one of each must be refused (the check can fail).
# Usage: shipped_files_test.sh ERYTHRO SOURCE_DIR   (registered with ctest)
set -euo pipefail
erythro=$1
src=$2
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT
n=0
for f in "$src"/studies/*.toml; do
  cp "$f" "$dir/"   # --list reads only, but a copy keeps the source tree clean whatever happens
  out=$("$erythro" sweep "$dir/$(basename "$f")" --list) || { echo "FAIL: $f refused"; exit 1; }
  cases=$(grep -c -v '^#' <<<"$out" || true)
  [ "$cases" -ge 1 ] || { echo "FAIL: $f lists no case"; exit 1; }
  echo "ok $(basename "$f"): $cases cases"
  n=$((n + 1))
done
for f in "$src"/docs/studies/convergence/*.toml; do   # the convergence study (docs/studies/convergence.md)
  cp "$f" "$dir/"
  out=$("$erythro" sweep "$dir/$(basename "$f")" --list) || { echo "FAIL: $f refused"; exit 1; }
  grep -q -- "--coefficients moduli" <<<"$out" || { echo "FAIL: $f has no moduli-mode case"; exit 1; }
  echo "ok $(basename "$f"): $(grep -c -v '^#' <<<"$out") cases"
done
# Physical moduli wherever coefficients are: a study varying set.mu and the mode, a calibration
# fitting mu and K_A; each case's command line carries them.
cat > "$dir/moduli-study.toml" <<'TOML'
[study]
name = "moduli-study"
scenario = "indent"
[fixed]
preset = "T4.1-3D"
n = 122
"set.kappa" = "2e-19 J"
[vary]
"set.mu" = ["3 uN/m", "6 uN/m"]
coefficients = ["moduli", "thesis_transfer"]
TOML
out=$("$erythro" sweep "$dir/moduli-study.toml" --list) || { echo "FAIL: a study with moduli refused"; exit 1; }
grep -qF -- "--set 'mu=6 uN/m'" <<<"$out" && grep -q -- "--coefficients thesis_transfer" <<<"$out" && grep -qF -- "--set 'kappa=2e-19 J'" <<<"$out" ||
  { echo "FAIL: the moduli study's cases lack their settings"; echo "$out"; exit 1; }
cat > "$dir/moduli-cal.toml" <<'TOML'
[calibration]
name = "moduli-cal"
[coefficients]
mu = { start = "6 uN/m", lower = "1 uN/m", upper = "20 uN/m" }
K_A = { start = "0.005 N/m", lower = "1e-4 N/m", upper = "1 N/m" }
[loading.indent]
scenario = "indent"
preset = "T4.1-3D"
n = 122
[[target]]
loading = "indent"
key = "height_um"
value = 2.1
relative_sigma = 0.1
TOML
out=$("$erythro" calibrate "$dir/moduli-cal.toml" --list) || { echo "FAIL: a calibration of moduli refused"; exit 1; }
grep -qF -- "mu=6 uN/m" <<<"$out" || { echo "FAIL: the calibration's start lacks mu"; echo "$out"; exit 1; }
for d in "$src"/calibrations/*/; do cp -r "$d" "$dir/"; done   # data a calibration reads (measured curves)
for f in "$src"/calibrations/*.toml; do
  cp "$f" "$dir/"
  out=$("$erythro" calibrate "$dir/$(basename "$f")" --list) || { echo "FAIL: $f refused"; exit 1; }
  starts=$(grep -c '^start case' <<<"$out" || true)
  [ "$starts" -ge 1 ] || { echo "FAIL: $f lists no start case"; exit 1; }
  echo "ok $(basename "$f"): $starts loadings"
  n=$((n + 1))
done
# erythro's fitted sets (docs/studies/fitted-sets.md): their targets are read from data/targets/, as in
# the repository's tree; every one is fitted in moduli mode at N = 1922 and holds something back.
mkdir -p "$dir/tree/calibrations/erythro" "$dir/tree/data"
cp -r "$src/data/targets" "$dir/tree/data/"
for f in "$src"/calibrations/erythro/*.toml; do
  cp "$f" "$dir/tree/calibrations/erythro/"
  out=$("$erythro" calibrate "$dir/tree/calibrations/erythro/$(basename "$f")" --list) || { echo "FAIL: $f refused"; exit 1; }
  grep -q -- "--n 1922 --coefficients moduli" <<<"$out" || { echo "FAIL: $f is not fitted in moduli mode at N = 1922"; echo "$out"; exit 1; }
  grep -q "held back" <<<"$out" || { echo "FAIL: $f holds nothing back"; echo "$out"; exit 1; }
  echo "ok $(basename "$f") (erythro's fits)"
  n=$((n + 1))
done
# The fitted-sets study's other files (docs/studies/fitted-sets.md §8): the morphology attempt (a
# calibration) and its grid (a study).
cp "$src/docs/studies/fitted-sets/attempt-morphology-3d.toml" "$src/docs/studies/fitted-sets/morphology-grid.toml" "$dir/"
"$erythro" calibrate "$dir/attempt-morphology-3d.toml" --list | grep -q "held back" || { echo "FAIL: attempt-morphology-3d.toml"; exit 1; }
[ "$("$erythro" sweep "$dir/morphology-grid.toml" --list | grep -c -v '^#')" -eq 36 ] || { echo "FAIL: morphology-grid.toml is not its 36 cases"; exit 1; }
echo "ok attempt-morphology-3d.toml, morphology-grid.toml"
for f in "$src"/docs/studies/model-families/*.toml; do   # the model families' universality fits (docs/studies/model-families.md)
  cp "$f" "$dir/"
  out=$("$erythro" calibrate "$dir/$(basename "$f")" --list) || { echo "FAIL: $f refused"; exit 1; }
  grep -q -- "--preset [FL]20" <<<"$out" || { echo "FAIL: $f runs no model family's preset"; echo "$out"; exit 1; }
  echo "ok $(basename "$f")"
done
[ "$n" -ge 2 ] || { echo "FAIL: no shipped files found under $src"; exit 1; }
# The check can fail: an unknown option in a study, an unknown key in a calibration.
first_study=$(ls "$src"/studies/*.toml | head -1)
sed 's/^\[fixed\]/[fixed]\nprobe-colour = "red"/' "$first_study" > "$dir/broken-study.toml"
if "$erythro" sweep "$dir/broken-study.toml" --list > /dev/null 2> "$dir/err"; then echo "FAIL: a broken study was accepted"; exit 1; fi
grep -q "probe-colour" "$dir/err" || { echo "FAIL: the refusal does not name the field"; cat "$dir/err"; exit 1; }
first_cal=$(ls "$src"/calibrations/*.toml | head -1)
sed 's/^\[calibration\]/[calibration]\nmax_iteration = 3/' "$first_cal" > "$dir/broken-cal.toml"
if "$erythro" calibrate "$dir/broken-cal.toml" --list > /dev/null 2> "$dir/err"; then echo "FAIL: a broken calibration was accepted"; exit 1; fi
grep -q "max_iteration" "$dir/err" || { echo "FAIL: the refusal does not name the field"; cat "$dir/err"; exit 1; }
echo "all $n shipped files valid; broken copies refused"
