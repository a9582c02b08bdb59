#!/bin/bash
# Two `erythro sweep` processes on one fresh study at once, TRIALS times: how many case runs
# (every stored case row, counted by a trigger) and how many `error` rows were stored (counted
# as they are stored, so that an error row replaced later still counts), per trial and in total.
# Usage: scripts/concurrent_sweeps.sh ERYTHRO [TRIALS=10] [WORKDIR=/tmp/erythro-concurrent]
set -u
bin=$(realpath "$1"); trials=${2:-10}; work=${3:-/tmp/erythro-concurrent}
rm -rf "$work"; mkdir -p "$work"
total_runs=0; total_errors=0; total_final_errors=0; cases=8
for t in $(seq 1 "$trials"); do
  d=$work/trial-$t; mkdir -p "$d"
  cat > "$d/study.toml" <<'TOML'
[study]
name = "concurrent"
scenario = "rest"
keep_outputs = false
[fixed]
preset = "T4.1-2D"
[vary]
n = [40, 60]
"scale.k_b" = [0.5, 1, 2, 4]
TOML
  # The tables of schema 1 (what every erythro creates or migrates), in WAL mode as erythro makes
  # them, and a log of every store (a trigger).
  sqlite3 "$d/concurrent.sqlite" <<'SQL' > /dev/null
PRAGMA journal_mode = WAL;
CREATE TABLE meta(key TEXT PRIMARY KEY, value TEXT NOT NULL);
CREATE TABLE cases(hash TEXT PRIMARY KEY, position INTEGER NOT NULL, label TEXT NOT NULL, scenario TEXT NOT NULL,
  inputs_json TEXT NOT NULL, args_json TEXT NOT NULL, status TEXT NOT NULL, exit_code INTEGER NOT NULL,
  message TEXT NOT NULL, summary_json TEXT NOT NULL, erythro_version TEXT NOT NULL);
CREATE TABLE scalars(hash TEXT NOT NULL, key TEXT NOT NULL, value REAL, PRIMARY KEY(hash, key));
CREATE TABLE curves(hash TEXT NOT NULL, name TEXT NOT NULL, csv TEXT NOT NULL, PRIMARY KEY(hash, name));
CREATE TABLE timing(hash TEXT PRIMARY KEY, wall_s REAL, started_utc TEXT, finished_utc TEXT, worker TEXT, timing_json TEXT);
CREATE TABLE runlog(hash TEXT, status TEXT, message TEXT);
CREATE TRIGGER log_store AFTER INSERT ON cases BEGIN INSERT INTO runlog VALUES(new.hash, new.status, new.message); END;
SQL
  "$bin" sweep "$d/study.toml" > "$d/a.json" 2> "$d/a.err" & a=$!
  "$bin" sweep "$d/study.toml" > "$d/b.json" 2> "$d/b.err" & b=$!
  wait $a; rca=$?; wait $b; rcb=$?
  runs=$(sqlite3 "$d/concurrent.sqlite" "SELECT count(*) FROM runlog")
  errors=$(sqlite3 "$d/concurrent.sqlite" "SELECT count(*) FROM runlog WHERE status = 'error'")
  final=$(sqlite3 "$d/concurrent.sqlite" "SELECT count(*) FROM cases WHERE status = 'error'")
  stored=$(sqlite3 "$d/concurrent.sqlite" "SELECT count(*) FROM cases")
  echo "trial $t: exit codes $rca $rcb, case runs $runs (cases $cases, stored $stored), error rows stored $errors, error rows at the end $final"
  total_runs=$((total_runs + runs)); total_errors=$((total_errors + errors)); total_final_errors=$((total_final_errors + final))
done
echo "total over $trials trials: case runs $total_runs (of $((trials * cases)) cases), error rows stored $total_errors, error rows at the end $total_final_errors"
