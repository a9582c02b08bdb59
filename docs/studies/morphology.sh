#!/usr/bin/env bash
# The morphology studies (thesis Ch. 7 and App. C, and beyond: stomatocytes, loading
# non-discocytes), each one command:
#   bash docs/studies/morphology.sh STUDY [STUDY...]
# STUDY: stages-2d stages-3d stages-3d-T6.1 stages-refine appc stomatocyte-3d stomatocyte-2d ade-3d stretch-stages indent-stages all;
#        or `tabulate STUDY...` to rebuild tables from finished runs
# Environment: ERYTHRO (default build/release/erythro), OUT (default out/studies/morphology),
# JOBS (parallel cases, default: the machine's cores), TIMEOUT (seconds per case, default 900).
# Each case is one `erythro shape`, `erythro stretch` or `erythro indent` run in
# $OUT/runs/<label>; each study's table is $OUT/<study>.tsv. Needs jq.
set -euo pipefail
ERYTHRO=${ERYTHRO:-build/release/erythro}
OUT=${OUT:-out/studies/morphology}
JOBS=${JOBS:-$(nproc)}
TIMEOUT=${TIMEOUT:-900}
mkdir -p "$OUT/runs"
# shellcheck source=docs/studies/lib.sh
source "$(dirname "${BASH_SOURCE[0]}")/lib.sh"
ALL_STUDIES="stages-2d stages-3d stages-3d-T6.1 stages-refine appc stomatocyte-3d stomatocyte-2d ade-3d stretch-stages indent-stages"
STAGES="stomatocyte-III stomatocyte-II stomatocyte-I discocyte echinocyte-I echinocyte-II echinocyte-III"
APPC="--preset T4.1-2D --n 80 --set R_A=0.6 --morphology N_sec=8 --morphology d0=50nm --morphology dP_ref=0.43um --morphology L_i=1.2um"

tabulate() {
  local study=$1 tsv=$OUT/$1.tsv
  case $study in
    stretch-stages | indent-stages)
      printf 'label\tstage\tpreset\trest_axial_um\trest_transverse_um\tF3.5_pN\tF7_pN\taxial7_um\ttransverse7_um\tindent_F_nN\trest_found\tconverged\twall_s\n' > "$tsv"
      for_each_run "$study" "$tsv" loading_row ;;
    *)
      printf 'label\tstage\tN_spic\tN_web_or_particles\talpha0_region_deg\talpha0_deg\tdetected\ttips_in_regions\ttip_radius_mean_um\ttip_radius_sd_um\tr_spic_um\theight_mean_um\tsphericity\tgyration_isotropy\tdiameter_um\tthickness_max_um\tthickness_min_um\tconcavity\tbranch\treduced_area_difference\tleaflet_dP_um\tenergy_J\tconverged\ttermination\titerations\tevaluations\twall_s\tevaluation_us\n' > "$tsv"
      for_each_run "$study" "$tsv" shape_row ;;
  esac
}

shape_row() {
  local label=$1 s=$2
  jq -r --arg l "$label" '[$l, .morphology.stage, (.morphology.N_spic // 0), (.morphology.N_web // .morphology.particles_per_region // 0),
      (.morphology.alpha0_deg_in_regions // "-"), .model.alpha0_deg, .morphology.spicules_detected, (.morphology.tips_in_regions // "-"),
      .morphology.spicule_tip_radius_um.mean, .morphology.spicule_tip_radius_um.sd, (.morphology.r_spic_um // "-"),
      .morphology.spicule_height_um.mean, .morphology.sphericity, .morphology.gyration_isotropy, .diameter_um, .thickness_max_um, .thickness_min_um,
      .concavity, .branch, (.morphology.reduced_area_difference // "-"),
      ((.morphology.leaflet_difference_um // []) | map(. * 1000 | round / 1000) | join(",")), .energy_J.total,
      .converged, .termination, .iterations, .evaluations, .wall_s, .morphology.cost.evaluation_us] | @tsv' "$s"
}

loading_row() {
  local label=$1 s=$2 c=$3
  local f35 f7 ax tr
  if [[ -f $c ]] && head -n 1 "$c" | grep -q stretch_um; then
    read -r f35 f7 ax tr < <(awk -F, 'NR == 1 { for (i = 1; i <= NF; ++i) col[$i] = i; next }
        { s = $col["stretch_um"] + 0 }
        s > 3.499 && s < 3.501 { f35 = $col["force_pN"] }
        s > 6.999 && s < 7.001 { f7 = $col["force_pN"]; ax = $col["axial_um"]; tr = $col["transverse_um"] }
        END { print f35, f7, ax, tr }' "$c")
  else f35=-; f7=-; ax=-; tr=-; fi
  jq -r --arg l "$label" --arg f35 "$f35" --arg f7 "$f7" --arg ax "$ax" --arg tr "$tr" \
    '[$l, (.model.morphology.stage // "discocyte"), .preset, (.rest_axial_um // "-"), (.rest_transverse_um // "-"), $f35, $f7, $ax, $tr,
      (.force_200nm_nN // "-"), (if .rest_found == null then "-" else .rest_found end), .converged, ((.rest_with_beads_wall_s // 0) + (.stretch_wall_s // 0) + (.wall_s // 0))] | @tsv' "$s"
}

# Thesis Fig. 7.4 (2D row) and the stomatocyte branch: T7.1-2D, N = 100.
study_stages-2d() {
  for st in $STAGES; do printf '%s\t--preset T7.1-2D --stage %s\n' "$st" "$st"; done | run_cases shape stages-2d
}

# Thesis Fig. 7.4 (3D row): T7.1-3D, N = 1922.
study_stages-3d() {
  for st in $STAGES; do printf '%s\t--preset T7.1-3D --stage %s\n' "$st" "$st"; done | run_cases shape stages-3d
}

# Tip radius against the mesh: Echinocyte II and III refined once (N = 7682); III also with FIRE
# (L-BFGS's line search fails on the refined stage).
study_stages-refine() {
  {
    printf 'echinocyte-II\t--preset T7.1-3D --stage echinocyte-II --refine 1\n'
    printf 'echinocyte-III\t--preset T7.1-3D --stage echinocyte-III --refine 1\n'
    printf 'echinocyte-III-fire\t--preset T7.1-3D --stage echinocyte-III --refine 1 --minimizer fire\n'
  } | run_cases shape stages-refine
}

# The echinocyte shapes the T6.1 stretching starts from: formed with T7.1, then re-minimised with
# T6.1's coefficients on the same regions (as `stretch --preset T6.1 --start-preset T7.1-3D`).
study_stages-3d-T6.1() {
  for st in discocyte echinocyte-I echinocyte-II echinocyte-III; do
    printf '%s\t--preset T6.1 --start-preset T7.1-3D --stage %s\n' "$st" "$st"
  done | run_cases shape stages-3d-T6.1
}

# App. C (Fig. C.4): N = 80, r = 3 um, R_A = 0.6, N_sec = 8, d0 = 50 nm, dP_ref = 0.43 um, L_i = 1.2 um,
# T4.1-2D coefficients; k_d = 100 J as printed and smaller, with each minimiser; beside it the
# local spontaneous curvature method on the same ring (8 regions of L_i, r_spic for the same turning).
study_appc() {
  {
    for m in lbfgs damped fire newton; do printf 'kd100J-%s\t%s --morphology k_d=100J --minimizer %s\n' "$m" "$APPC" "$m"; done
    for kd in 1e-12J 1e-11J 1e-10J 1e-9J 1e-8J 1e-6J; do printf 'kd%s-lbfgs\t%s --morphology k_d=%s --max-iterations 400000\n' "$kd" "$APPC" "$kd"; done
    for kd in 1e-10J 1e-9J; do printf 'kd%s-damped\t%s --morphology k_d=%s --minimizer damped --max-iterations 2000000\n' "$kd" "$APPC" "$kd"; done
    for m in lbfgs damped; do
      printf 'local-curvature-%s\t--preset T4.1-2D --n 80 --set R_A=0.6 --morphology N_spic=8 --morphology r_spic=0.3um --morphology L_spic=1.2um --minimizer %s --max-iterations 2000000\n' "$m" "$m"
    done
  } | run_cases shape appc
}

# Stomatocytes, 3D: (a) a uniform spontaneous angle above 180 deg; (b) one concave region
# (r_spic < 0: alpha0 above 180 deg there), its size L_spic and radius.
study_stomatocyte-3d() {
  {
    for a in 182 186 190 195; do printf 'alpha0-%s\t--preset T7.1-3D --set alpha0=%sdeg\n' "$a" "$a"; done
    for L in 2 3 4 6; do for r in -2 -1.5 -1 -0.6; do
      printf 'L%s-r%s\t--preset T7.1-3D --morphology N_spic=1 --morphology r_spic=%sum --morphology L_spic=%sum\n' "$L" "$r" "$r" "$L"
    done; done
  } | run_cases shape stomatocyte-3d
}

# Stomatocytes, 2D: uniform alpha0 cannot act on a ring (the total turning is fixed, and to
# second order the energy's alpha0 term is a constant), so one concave region (r_spic < 0).
study_stomatocyte-2d() {
  for L in 2 3 4 6 8; do for r in -2 -1.5 -1 -0.6; do
    printf 'L%s-r%s\t--preset T7.1-2D --morphology N_spic=1 --morphology r_spic=%sum --morphology L_spic=%sum\n' "$L" "$r" "$r" "$L"
  done; done | run_cases shape stomatocyte-2d
}

# Area-difference elasticity (3D) on T7.1: the reduced target da0 about the discocyte's own
# da = 1.05, at k_r = kappa = (sqrt(3)/2)(k_B/4) = 1.15e-15 J (the tan^2 bending's small-angle
# Helfrich modulus, NUMERICS-AND-MODELS.md) and 10x that.
study_ade-3d() {
  for kr in 1.15e-15J 1.15e-14J; do for da in 0.9 0.95 1.0 1.1 1.2 1.3; do
    printf 'kr%s-da%s\t--preset T7.1-3D --morphology k_r=%s --morphology da0=%s\n' "$kr" "$da" "$kr" "$da"
  done; done | run_cases shape ade-3d
}

# Deformability of each stage: optical-tweezer stretching at the same coefficients, (a) T7.1-3D (the
# shapes' own coefficients), (b) T6.1 (calibrated to Dao et al.), continued from the T7.1 shape.
study_stretch-stages() {
  for st in discocyte echinocyte-I echinocyte-II echinocyte-III; do
    printf 'T7.1-%s\t--preset T7.1-3D --stage %s\n' "$st" "$st"
    printf 'T6.1-%s\t--preset T6.1 --start-preset T7.1-3D --stage %s\n' "$st" "$st"
  done | run_cases stretch stretch-stages
}

# Indentation of each stage (2D, T7.1-2D; the probe on the cell's centre).
study_indent-stages() {
  for st in discocyte echinocyte-I echinocyte-II echinocyte-III stomatocyte-I; do
    printf 'T7.1-2D-%s\t--preset T7.1-2D --stage %s\n' "$st" "$st"
  done | run_cases indent indent-stages
}

main "$@"
