#!/usr/bin/env bash
# Opens generated reports in headless Chromium (Debian's chromium, driven by playwright-core from
# web/node_modules) and checks that they render: web/test/check_report.mjs (no script errors, the
# plots drawn, the 3D view drawn). Then breaks copies of a report (its data, its script, its
# shapes) and checks that the same test fails on each: a test that could not fail proves nothing.
#   browser_test.sh ERYTHRO WEB_DIR OUT_DIR
# Screenshots: OUT_DIR/*.png. Without Chromium, web/node_modules or a Node.js of 20 or newer the
# test is skipped (exit 77), unless ERYTHRO_REQUIRE_BROWSER=1 (CI sets it), where that is a failure.
set -uo pipefail
erythro=$1 web=$2 out=$3
skip() {
  if [[ "${ERYTHRO_REQUIRE_BROWSER:-0}" == 1 ]]; then echo "FAIL: $1 (ERYTHRO_REQUIRE_BROWSER=1)"; exit 1; fi
  echo "SKIP: $1"; exit 77
}
[[ -x /usr/bin/chromium ]] || skip "no /usr/bin/chromium (apt-get install chromium)"
[[ -d "$web/node_modules/playwright-core" ]] || skip "no $web/node_modules (cd web && npm ci)"
command -v node > /dev/null || skip "no node"
# playwright-core (web/package-lock.json) needs Node.js 20 or newer; Debian 12's nodejs is 18.
node_major=$(node -p 'process.versions.node.split(".")[0]' 2> /dev/null || echo 0)
(( node_major >= 20 )) || skip "node $(node --version 2> /dev/null) is older than playwright-core needs (20 or newer; Debian 12's nodejs is 18)"
rm -rf "$out" && mkdir -p "$out"
fail=0
check() {  # check NAME REPORT: must render
  if node "$web/test/check_report.mjs" "$2" --screenshot "$out/$1.png" > "$out/$1.json" 2>&1; then
    echo "ok: $1 rendered ($(grep -c '"ink"' "$out/$1.json") plots; screenshot $out/$1.png)"
  else
    echo "FAIL: $1 did not render:"; cat "$out/$1.json"; fail=1
  fi
}
broken() {  # broken NAME REPORT: must be caught
  if node "$web/test/check_report.mjs" "$2" > "$out/$1.json" 2>&1; then
    echo "FAIL: the broken report $1 passed the browser check:"; cat "$out/$1.json"; fail=1
  else
    echo "ok: broken report $1 caught: $(grep -m1 -A1 '"problems"' "$out/$1.json" | tail -1)"
  fi
}
run() { "$@" > "$out/run.log" 2>&1 || { rc=$?; [[ $rc == 3 ]] || { echo "FAIL: $* exited $rc"; cat "$out/run.log"; exit 1; }; }; }

# Reports of each kind: rest 3D (refined: frames with their own meshes), indentation 2D, stretching
# 3D, a validation (one case), a study, a Hertz fit of a curve.
run "$erythro" rest --preset T3.3 --n 122 --refine 1 --out "$out/rest" --quiet
run "$erythro" indent --preset T4.1-2D --depths 0nm 100nm 200nm --out "$out/indent" --quiet
run "$erythro" stretch --preset T6.1 --start-preset T3.3 --n 482 --stretches 0um 2um 4um --out "$out/stretch" --quiet
run "$erythro" validate --cases rest-2d --out "$out/validate" --quiet
mkdir -p "$out/study"
cat > "$out/study/mini.toml" <<'TOML'
[study]
name = "mini"
scenario = "rest"
[fixed]
preset = "T3.2"
[vary]
"scale.k_b" = [0.5, 1.0, 2.0]
TOML
run "$erythro" sweep "$out/study/mini.toml" --jobs 2 --quiet
printf 'depth_nm,force_nN\n0,0\n50,0.2\n100,0.910545\n150,1.8\n200,2.964407\n' > "$out/curve.csv"
run "$erythro" hertz-fit "$out/curve.csv" --radius 2.5um --height 2.1um --out "$out/hertz-fit"
for r in rest indent stretch validate hertz-fit; do check "$r" "$out/$r/report.html"; done
check study "$out/study/mini.report/report.html"

# Broken copies of the rest report: each must fail the check.
src="$out/rest/report.html"
# (1) data: the JSON cut in the middle.
python3 - "$src" "$out/broken-data.html" <<'PY'
import sys
s = open(sys.argv[1]).read()
a = s.index('id="erythro-report-data">') + len('id="erythro-report-data">')
b = s.index('</script>', a)
open(sys.argv[2], 'w').write(s[:a] + s[a:a + (b - a) // 2] + s[b:])
PY
# (2) script: the bundle cut short (a syntax error).
python3 - "$src" "$out/broken-script.html" <<'PY'
import sys
s = open(sys.argv[1]).read()
a = s.rindex('<script>') + len('<script>')
b = s.rindex('</script>')
open(sys.argv[2], 'w').write(s[:a] + s[a:b - 5000] + s[b:])
PY
# (3) shapes: a frame with one coordinate missing (valid JSON, inconsistent data).
python3 - "$src" "$out/broken-shapes.html" <<'PY'
import sys, json
s = open(sys.argv[1]).read()
a = s.index('id="erythro-report-data">') + len('id="erythro-report-data">')
b = s.index('</script>', a)
d = json.loads(s[a:b])
d['shapes']['frames'][-1]['positions'].pop()
open(sys.argv[2], 'w').write(s[:a] + json.dumps(d).replace('</', '<\\/') + s[b:])
PY
# (4) a plot with a series whose x and y differ in length.
python3 - "$src" "$out/broken-plot.html" <<'PY'
import sys, json
s = open(sys.argv[1]).read()
a = s.index('id="erythro-report-data">') + len('id="erythro-report-data">')
b = s.index('</script>', a)
d = json.loads(s[a:b])
d['figures'][0]['series'][0]['x'].pop()
open(sys.argv[2], 'w').write(s[:a] + json.dumps(d).replace('</', '<\\/') + s[b:])
PY
for b in broken-data broken-script broken-shapes broken-plot; do broken "$b" "$out/$b.html"; done
exit $fail
