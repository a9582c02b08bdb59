#!/usr/bin/env bash
# The thesis's indentation studies (Barns 2018, Ch. 4 and 5), each one command:
#   bash docs/studies/indentation.sh STUDY [STUDY...]
# STUDY: base sensitivity-n sensitivity-kcon coefficients adhesion previous-sets probes-sphere
#        probes-cone positions all; or `tabulate STUDY...` to rebuild tables from finished runs
# Environment: ERYTHRO (default build/release/erythro), OUT (default out/studies/indentation),
# JOBS (parallel cases, default: the machine's cores), TIMEOUT (seconds per case, default 900; a
# case cut off is tabulated as FAILED with its log). Independent cases run in parallel; each
# case is one `erythro indent` run in $OUT/runs/<label>; each study's table is $OUT/<study>.tsv
# (one row per case, from the runs' summary.json). Needs jq. A case that fails keeps its log.
set -euo pipefail
ERYTHRO=${ERYTHRO:-build/release/erythro}
OUT=${OUT:-out/studies/indentation}
JOBS=${JOBS:-$(nproc)}
mkdir -p "$OUT/runs"
TIMEOUT=${TIMEOUT:-900}

D3="--depths 0nm 50nm 100nm 150nm 200nm"   # coarse depth list where only F(100), F(200) matter
T2D="--preset T4.1-2D"                     # N = 400, 8.5 um adhered arc (the validated dome)
T3D="--preset T4.1-3D --n 482 --refine 1"  # N = 1922, 50% of particles adhered

# shellcheck source=docs/studies/lib.sh
source "$(dirname "${BASH_SOURCE[0]}")/lib.sh"
ALL_STUDIES="base sensitivity-n sensitivity-kcon coefficients adhesion previous-sets probes-sphere positions probes-cone"

# One row per case: the inputs and the numbers the thesis's figures show.
tabulate() {
  local study=$1 tsv=$OUT/$1.tsv
  printf 'label\tn\tprobe\tposition_um\tcontact_factor\tk_con_N_per_m\theight_um\tcontact_diameter_um\tcontact_area_um2\tcontact_length_um\tupper_surface\tdimple_um\tF100_nN\tF200_nN\tF200_vertical_nN\tF200_horizontal_nN\tE_hertz_kPa\tE_hertz_eff_kPa\tE_dimitriadis_kPa\tE_dimitriadis_eff_kPa\tE_dimitriadis_contact_h_kPa\tE_dimitriadis_eff_contact_h_kPa\tE_briscoe_kPa\tR_surface_um\tR_eff_um\th_contact_um\tmax_pen_nm\tslip\tslip_nm\ttip_through\ttip_through_nm\tconverged\tevaluations\tindent_s\n' > "$tsv"
  for_each_run "$study" "$tsv" indent_row
}

# One row: label summary.json curve.csv
indent_row() {
  local label=$1 s=$2 c=$3
    local last
    last=$(awk -F, 'NR == 1 { for (i = 1; i <= NF; ++i) col[$i] = i; next }
                    $col["depth_nm"] + 0 > 199.99 && $col["depth_nm"] + 0 < 200.01 { print $col["vertical_force_nN"] "\t" $col["horizontal_force_nN"] }' "$c")
    [[ -n $last ]] || last=$'null\tnull'
    jq -r --arg l "$label" --arg last "$last" '
      def r(k): if . == null then "null" else (. * k | round) / k end;
      def e(key): (.hertz[key].E_kPa // null) | r(1000);
      [ $l, .n, .probe.shape + (if .probe.diameter_um then " d" + (.probe.diameter_um|tostring) else "" end)
               + (if .probe.tip_radius_um then " r" + (.probe.tip_radius_um*1000|round|tostring) + "nm" else "" end)
               + (if .probe.half_angle_deg then " " + (.probe.half_angle_deg|tostring) + "deg" else "" end),
        .probe.position_um, (.contact_factor // "default"), (.contact_stiffness_N_per_m|r(1000)),
        (.height_um|r(1000)), (.contact_diameter_um|r(1000)), ((.contact_area_um2 // null)|r(100)), ((.contact_length_um // null)|r(1000)),
        .upper_surface, (.adhesion.dimple_depth_um|r(1000)), (.force_100nm_nN|r(10000)), (.force_200nm_nN|r(10000)),
        ($last|split("\t")[0]), ($last|split("\t")[1]),
        e("hertz"), e("hertz_effective"), e("dimitriadis"), e("dimitriadis_effective"), e("dimitriadis_contact_height"),
        e("dimitriadis_effective_contact_height"), e("briscoe"),
        (.surface_radius_um|r(1000)), (.effective_radius_um|r(1000)), (.contact_height_um|r(1000)), (.max_penetration_nm|r(10000)),
        .slip.detected, (.slip.depth_nm // "null"), .tip_through_membrane.detected, (.tip_through_membrane.depth_nm // "null"),
        .converged, .evaluations, (.indent_wall_s|r(100)) ] | map(tostring) | @tsv' "$s"
}

study_base() {   # Fig. 4.6-4.8: the validated 2D and 3D cases, full curves (energy per term in curve.csv)
  printf '%s\t%s\n' 2d "$T2D" 3d "$T3D" | run_cases indent base
}
study_sensitivity-n() {   # Sec. 4.2.3, Fig. 4.2: particle number
  { for a in "--n 100" "--n 200" "--n 400" "--n 400 --refine 1" "--n 400 --refine 2"; do
      printf '2d-%s\t--preset T4.1-2D %s --depths 0nm 100nm 200nm\n' "${a//[^0-9a-z]/}" "$a"; done
    for a in "--n 482" "--n 482 --refine 1" "--n 482 --refine 2"; do
      printf '3d-%s\t--preset T4.1-3D %s --depths 0nm 100nm 200nm\n' "${a//[^0-9a-z]/}" "$a"; done; } | run_cases indent sensitivity-n
}
study_sensitivity-kcon() {   # Sec. 4.2.3, Fig. 4.3: contact stiffness (factor x k_b / (edge x radius))
  for f in 10 30 100 300 1000 3000 10000; do
    printf '2d-f%s\t%s --contact-factor %s --depths 0nm 100nm 200nm\n' "$f" "$T2D" "$f"
    printf '3d-f%s\t%s --contact-factor %s --depths 0nm 100nm 200nm\n' "$f" "$T3D" "$f"
  done | run_cases indent sensitivity-kcon
}
study_coefficients() {   # Sec. 4.3.2, Fig. 4.9, 4.10: each coefficient 0.1x-10x, F at 100 and 200 nm
  { printf '2d-base\t%s %s\n3d-base\t%s %s\n' "$T2D" "$D3" "$T3D" "$D3"
    for k in k_l k_b k_a; do for f in 0.1 0.3 3 10; do printf '2d-%s-x%s\t%s --scale %s=%s %s\n' "$k" "$f" "$T2D" "$k" "$f" "$D3"; done; done
    for k in k_L k_B k_A k_V; do for f in 0.1 0.3 3 10; do printf '3d-%s-x%s\t%s --scale %s=%s %s\n' "$k" "$f" "$T3D" "$k" "$f" "$D3"; done; done
  } | run_cases indent coefficients
}
study_adhesion() {   # Sec. 4.3.3, Fig. 4.11, 4.12: adhesion level -> dome or biconcave (adhesion only)
  { for d in 4.0 4.5 5.0 5.5 6.0 6.5 7.0 7.5 8.0; do printf '2d-cd%s\t%s --contact-diameter %sum --depths 0nm\n' "$d" "$T2D" "$d"; done
    printf '2d-arc8.5\t%s --contact-length 8.5um --depths 0nm\n' "$T2D"
    for d in 4.0 4.5 5.0 5.5 6.0 6.5 7.0 7.5 8.0 8.5 9.0; do printf '3d-cd%s\t%s --contact-diameter %sum --depths 0nm\n' "$d" "$T3D" "$d"; done
    printf '3d-half\t%s --adhered-fraction 0.5 --depths 0nm\n' "$T3D"; } | run_cases indent adhesion
}
study_previous-sets() {   # Sec. 4.3.4, Fig. 4.13: earlier studies' 2D coefficients (Table 3.1, k = k_base x N, N = 400)
  { printf 'tsubota104\t%s --set k_l=4.4e6N/m --set k_b=2.64e-9J/rad --set k_a=1.0e-5J\n' "$T2D"
    printf 'wang105-min\t%s --set k_l=10N/m --set k_b=5.2e-13J/rad --set k_a=1.0e-9J\n' "$T2D"
    printf 'wangxing107-min\t%s --set k_l=0.1N/m --set k_b=5.2e-15J/rad --set k_a=1.0e-11J\n' "$T2D"
    printf 'wangxing107-max\t%s --set k_l=4.8N/m --set k_b=2.64e-13J/rad --set k_a=5.0e-10J\n' "$T2D"; } | run_cases indent previous-sets
}
study_probes-sphere() {   # Sec. 5.3.1.1, Fig. 5.3: spheres 1-9 um on the 2D dome
  for d in 1 2 3 4 5 6 7 8 9; do printf 'd%s\t%s --probe sphere --probe-diameter %sum\n' "$d" "$T2D" "$d"; done | run_cases indent probes-sphere
}
study_probes-cone() {   # Sec. 5.3.1.2, Fig. 5.4, 5.5: cones on the 2D dome at N = 3200 (as the thesis)
  { for r in 10 25 50 75 100; do printf 'r%snm-20deg\t%s --refine 3 --probe cone --tip-radius %snm --half-angle 20deg %s\n' "$r" "$T2D" "$r" "$D3"; done
    for a in 10 30 40 50 60; do printf 'r10nm-%sdeg\t%s --refine 3 --probe cone --tip-radius 10nm --half-angle %sdeg %s\n' "$a" "$T2D" "$a" "$D3"; done
    printf 'r10nm-20deg-n400\t%s --probe cone --tip-radius 10nm --half-angle 20deg %s\n' "$T2D" "$D3"; } | run_cases indent probes-cone
}
study_positions() {   # Sec. 5.3.2, Fig. 5.7-5.11: 5 um sphere over the dome (8.5 um arc) and biconcave (5.5 um) cells
  for p in 0 0.5 1 1.5 2 2.5 3 3.5 4; do
    printf 'dome-x%s\t%s --position %sum\n' "$p" "$T2D" "$p"
    printf 'biconcave-x%s\t%s --contact-diameter 5.5um --position %sum\n' "$p" "$T2D" "$p"
  done | run_cases indent positions
}

main "$@"
