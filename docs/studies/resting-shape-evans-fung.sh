#!/usr/bin/env bash
# Study: why erythro's resting shapes do not match Evans & Fung (1972) as the thesis
# (Barns 2018, Sec. 3.3) says they do, and what does match. Re-runnable:
#   ERYTHRO=path/to/erythro OUT=dir bash docs/studies/resting-shape-evans-fung.sh [sections]
# sections: conv mesh traj scan grid geom (default: all). Runs ONE erythro process at a time.
# Output: $OUT/results.tsv (one row per run), $OUT/traj_*.tsv (trajectories), run folders.
set -euo pipefail
ERYTHRO=${ERYTHRO:-build/release/erythro}
OUT=${OUT:-/tmp/ef-study/out}
MINIMIZER=${MINIMIZER:-fire}   # FIRE: the erythro default when the literal-preset numbers were taken
SECTIONS=${*:-conv mesh traj scan grid geom}
mkdir -p "$OUT/cases" "$OUT/runs"
RES=$OUT/results.tsv
[[ -f $RES ]] || printf 'label\tpreset\tdim\tn\tscaling\tminimizer\tconverged\ttermination\titer\tD_um\tDminor_um\ttmax_um\ttcentre_um\tv\tbranch\tconcavity\tEF_rms\tEF_max\tPonder_rms\tE_total_J\tE_stretch\tE_bend\tgyr_eig\n' > "$RES"

# run LABEL PRESET "toml [model] lines (\n-separated, may be empty)" "toml [run] lines" [CLI args...]
run() {
  local label=$1 preset=$2 model=$3 runcfg=$4; shift 4
  local dir=$OUT/runs/$label case=$OUT/cases/$label.toml
  # The minimiser is always named (the CLI default changed from fire to lbfgs during this
  # study); a --minimizer flag after it overrides the case file.
  { printf '[case]\nscenario = "rest"\npreset = "%s"\n' "$preset"
    [[ -n $model ]] && printf '[model]\n%b\n' "$model"
    printf '[run]\nminimizer = "%s"\n' "$MINIMIZER"
    [[ -n $runcfg ]] && printf '%b\n' "$runcfg"; } > "$case"
  rm -rf "$dir"
  # A non-converged run exits non-zero but still writes summary.json: keep its row.
  "$ERYTHRO" rest --case "$case" "$@" --out "$dir" --quiet >"$OUT/runs/$label.log" 2>&1 || true
  if [[ ! -f $dir/summary.json ]]; then
    printf '%s\t%s\tFAILED (%s)\n' "$label" "$preset" "$(grep -m1 '^erythro:' "$OUT/runs/$label.log")" >> "$RES"; return 0; fi
  jq -r --arg l "$label" --arg p "$preset" '[ $l, $p, .dim, .n, .model.scaling, .minimizer, .converged, .termination, .iterations,
     (.diameter_um|.*1000|round/1000), ((.diameter_minor_um // 0)|.*1000|round/1000),
     (.thickness_max_um|.*1000|round/1000), (.thickness_min_um|.*1000|round/1000),
     (.reduced_volume|.*1000|round/1000), .branch, .concavity,
     (.evans_fung.rms_um|.*1000|round/1000), (.evans_fung.max_um|.*1000|round/1000),
     (.ponder.rms_um|.*1000|round/1000), .energy_J.total, .energy_J.stretch, .energy_J.bending,
     (.gyration_eigenvalues_um2|map(.*100|round/100)|join("/")) ] | @tsv' "$dir/summary.json" >> "$RES"
}

# trajectory LABEL: measure every snapshot of a finished run (iteration from shapes.pvd)
trajectory() {
  local label=$1 dir=$OUT/runs/$1 t=$OUT/traj_$1.tsv
  printf 'iteration\tD_um\ttmax_um\ttcentre_um\tv\tbranch\tconcavity\tEF_rms\tEF_max\tPonder_rms\n' > "$t"
  grep -o 'timestep="[0-9]*"[^>]*file="[^"]*"' "$dir/shapes.pvd" | sed 's/timestep="\([0-9]*\)".*file="\([^"]*\)"/\1 \2/' |
  while read -r it f; do
    "$ERYTHRO" measure --shape "$dir/$f" 2>/dev/null | jq -r --arg it "$it" '[ $it, (.diameter_um|.*1000|round/1000),
      (.thickness_max_um|.*1000|round/1000), (.thickness_min_um|.*1000|round/1000), ((.reduced_volume // 0)|.*1000|round/1000),
      .branch, .concavity, (.evans_fung.rms_um|.*1000|round/1000), (.evans_fung.max_um|.*1000|round/1000),
      (.ponder.rms_um|.*1000|round/1000) ] | @tsv' >> "$t" || printf '%s\tmeasure failed\n' "$it" >> "$t"
  done
}

has() { [[ " $SECTIONS " == *" $1 "* ]]; }

# ---- Q1: coefficient convention -------------------------------------------------------------
if has conv; then
  for p in T3.2 T3.2-printed T3.3 T4.1-2D T4.1-3D; do
    for s in none multiply_by_n divide_by_n; do run "conv_${p}_$s" "$p" "" "" --scaling "$s"; done
  done
  run conv_T3.2_n400 T3.2 "" "" --n 400
fi

# ---- Q2: mesh, start, minimiser (T3.3 unless stated) ----------------------------------------
if has mesh; then
  run mesh_482 T3.3 "" ""
  run mesh_1922 T3.3 "" "" --n 1922
  run mesh_482r1 T3.3 "" "" --refine 1
  run mesh_122 T3.3 "" "" --n 122
  run mesh_482_tol1e-8 T3.3 "" "" --force-tolerance 1e-8
  for s in 2 3 4 5; do run "mesh_seed$s" T3.3 "" "" --seed $s; done
  for a in 10nm 100nm; do run "mesh_pert$a" T3.3 "" "" --perturbation $a; done
  run mesh_pert100nm_seed3 T3.3 "" "" --perturbation 100nm --seed 3
  for m in lbfgs damped; do run "mesh_min_$m" T3.3 "" "" --minimizer $m --max-iterations 400000; done
  run mesh_1922_lbfgs T3.3 "" "" --n 1922 --minimizer lbfgs
  run mesh_482r1_damped T3.3 "" "" --refine 1 --minimizer damped --max-iterations 400000
  # 2D T3.2 start and minimiser
  for s in 2 3; do run "mesh_T3.2_seed$s" T3.2 "" "" --seed $s; done
  run mesh_T3.2_pert100nm T3.2 "" "" --perturbation 100nm
  for m in lbfgs damped; do run "mesh_T3.2_$m" T3.2 "" "" --minimizer $m --max-iterations 400000; done
  run mesh_T3.2_r1 T3.2 "" "" --refine 1
  run mesh_T3.2_r3 T3.2 "" "" --refine 3
  # T4.1-2D (a "circular" result) from other starts
  for s in 2 3; do run "mesh_T4.1-2D_seed$s" T4.1-2D "" "" --seed $s; done
  run mesh_T4.1-2D_pert100nm T4.1-2D "" "" --perturbation 100nm
  run mesh_T4.1-2D_n50 T4.1-2D "" "" --n 50
  run mesh_T4.1-2D_lbfgs T4.1-2D "" "" --minimizer lbfgs
  run mesh_T4.1-3D_482 T4.1-3D "" "" --n 482
  run mesh_T4.1-3D_482_lbfgs T4.1-3D "" "" --n 482 --minimizer lbfgs
fi

# ---- Q3: trajectories -----------------------------------------------------------------------
if has traj; then
  run traj_T3.2_fire T3.2 "" 'snapshot_every = 100'
  trajectory traj_T3.2_fire
  run traj_T3.2_damped T3.2 "" 'snapshot_every = 500' --minimizer damped --max-iterations 400000
  trajectory traj_T3.2_damped
  run traj_T3.3_fire T3.3 "" 'snapshot_every = 100'
  trajectory traj_T3.3_fire
  run traj_T3.3_damped T3.3 "" 'snapshot_every = 500' --minimizer damped --max-iterations 400000
  trajectory traj_T3.3_damped
fi

# ---- Q4: coefficient-ratio scans ------------------------------------------------------------
if has scan; then
  # 3D T3.3, N=482: k_B, then k_L, then k_A, one at a time (others as printed)
  for f in 0.1 0.2 0.5 2 5 10; do
    run "scan3_kB_x$f" T3.3 "k_B = \"$(python3 -c "print(1.8e-14*$f)") J/rad\"" ""
    run "scan3_kL_x$f" T3.3 "k_L = \"$(python3 -c "print(1.8e-3*$f)") N/m\"" ""
  done
  for f in 0.01 0.1 10; do run "scan3_kA_x$f" T3.3 "k_A = \"$(python3 -c "print(1.8e12*$f)") J/m^4\"" ""; done
  # 2D T3.2 at N=50 and N=400: k_b and k_l
  for n in 50 400; do
    for f in 0.1 0.01 1e-3 1e-4 10; do
      run "scan2_n${n}_kb_x$f" T3.2 "n = $n\nk_b = \"$(python3 -c "print(3.3e-10*$f)") J/rad\"" ""
    done
    for f in 1e-3 1e-5 1e-7; do
      run "scan2_n${n}_kl_x$f" T3.2 "n = $n\nk_l = \"$(python3 -c "print(5.5e5*$f)") N/m\"" ""
    done
  done
fi

# ---- Q4b: 3D T3.3 grid around the best ratio (k_L/k_B up), then checks of the best ----------
if has grid; then
  kv() { python3 -c "print($1*$2)"; }
  for f in 20 50 100; do run "grid3_kL_x$f" T3.3 "k_L = \"$(kv 1.8e-3 $f) N/m\"" ""; done
  for f in 0.05 0.02; do run "grid3_kB_x$f" T3.3 "k_B = \"$(kv 1.8e-14 $f) J/rad\"" ""; done
  for fl in 5 10 20; do for fb in 0.5 2; do
    run "grid3_kL_x${fl}_kB_x$fb" T3.3 "k_L = \"$(kv 1.8e-3 $fl) N/m\"\nk_B = \"$(kv 1.8e-14 $fb) J/rad\"" ""
  done; done
  for fa in 0.1 10; do run "grid3_kL_x10_kA_x$fa" T3.3 "k_L = \"$(kv 1.8e-3 10) N/m\"\nk_A = \"$(kv 1.8e12 $fa) J/m^4\"" ""; done
  run grid3_kL_x10_kV_x10 T3.3 "k_L = \"$(kv 1.8e-3 10) N/m\"\nk_V = \"1e-9 J\"" ""
  for f in 7 9 11 12 15; do run "grid3_kL_x$f" T3.3 "k_L = \"$(kv 1.8e-3 $f) N/m\"" ""; done
  # robustness of the best: minimiser, seed, mesh
  run grid3_kL_x10_lbfgs T3.3 "k_L = \"$(kv 1.8e-3 10) N/m\"" "" --minimizer lbfgs
  run grid3_kL_x10_seed3_100nm T3.3 "k_L = \"$(kv 1.8e-3 10) N/m\"" "" --seed 3 --perturbation 100nm
  run grid3_kL_x10_r1 T3.3 "k_L = \"$(kv 1.8e-3 10) N/m\"" "" --refine 1
  run grid3_kL_x10_1922_lbfgs T3.3 "k_L = \"$(kv 1.8e-3 10) N/m\"" "" --n 1922 --minimizer lbfgs
  run grid3_kL_x12_lbfgs T3.3 "k_L = \"$(kv 1.8e-3 12) N/m\"" "" --minimizer lbfgs
  for f in 15 20; do run "grid3_kL_x${f}_lbfgs" T3.3 "k_L = \"$(kv 1.8e-3 $f) N/m\"" "" --minimizer lbfgs; done
  run grid3_kL_x12_r1_lbfgs T3.3 "k_L = \"$(kv 1.8e-3 12) N/m\"" "" --refine 1 --minimizer lbfgs
  run grid3_kL_x12_r1 T3.3 "k_L = \"$(kv 1.8e-3 12) N/m\"" "" --refine 1
  run grid3_kB_x0.1_r1 T3.3 "k_B = \"$(kv 1.8e-14 0.1) J/rad\"" "" --refine 1
  # the other 3D presets at N=482, placed on the same k_L r^2/k_B axis
  for p in T6.1 T7.1-3D; do run "grid3_${p}_482" "$p" "n = 482" ""; done
  # 2D T3.2: the shape is an elastica fixed by perimeter and area; only the path depends on k_b
  run grid2_n400_r3 T3.2 "" "" --refine 3
  run grid2_n400_lbfgs T3.2 "n = 400" "" --minimizer lbfgs
fi

# ---- Q5: geometry targets (reduced volume / area, cell size) -------------------------------
if has geom; then
  # E-F shape: A = 134.1 um^2 (R_eqA = 3.267 um), V = 94.1 um^3, v = 0.644;
  # 2D section: perimeter 19.27 um (r = 3.067 um), section area 13.63 um^2, reduced area 0.461
  for rv in 0.58 0.62 0.644 0.66 0.68; do run "geom3_RV$rv" T3.3 "R_V = $rv\nradius = \"3.267 um\"" ""; done
  for f in 5 10 15; do
    run "geom3_RV0.644_kL_x$f" T3.3 "R_V = 0.644\nradius = \"3.267 um\"\nk_L = \"$(python3 -c "print(1.8e-3*$f)") N/m\"" ""
  done
  run geom3_RV0.644_kL_x10_r1 T3.3 "R_V = 0.644\nradius = \"3.267 um\"\nk_L = \"1.8e-2 N/m\"" "" --refine 1
  run geom3_RV0.62_kL_x10 T3.3 "R_V = 0.62\nradius = \"3.267 um\"\nk_L = \"1.8e-2 N/m\"" ""
  for ra in 0.44 0.461 0.50; do
    run "geom2_RA${ra}_r3.067_n50" T3.2 "R_A = $ra\nradius = \"3.067 um\"" ""
    run "geom2_RA${ra}_r3.067_n400" T3.2 "R_A = $ra\nradius = \"3.067 um\"" "" --refine 3
  done
fi
echo "done: $RES"
