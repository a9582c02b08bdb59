#!/usr/bin/env bash
# The thesis's optical-tweezer stretching studies (Barns 2018, Ch. 6), each one command:
#   bash docs/studies/stretching.sh STUDY [STUDY...]
# STUDY: base sensitivity-kcon coefficients beads contact indentation-set reproduce all; or
#        `tabulate STUDY...` to rebuild tables from finished runs
# Environment: ERYTHRO (default build/release/erythro), OUT (default out/studies/stretching),
# JOBS (parallel cases, default: the machine's cores), TIMEOUT (seconds per case, default 900; a
# case cut off is tabulated as FAILED with its log). Independent cases run in parallel; each
# case is one `erythro stretch` run in $OUT/runs/<label>; each study's table is $OUT/<study>.tsv
# (one row per case, from the runs' summary.json and curve.csv). Needs jq.
set -euo pipefail
ERYTHRO=${ERYTHRO:-build/release/erythro}
OUT=${OUT:-out/studies/stretching}
JOBS=${JOBS:-$(nproc)}
TIMEOUT=${TIMEOUT:-900}
mkdir -p "$OUT/runs"
# shellcheck source=docs/studies/lib.sh
source "$(dirname "${BASH_SOURCE[0]}")/lib.sh"
ALL_STUDIES="base sensitivity-kcon coefficients beads contact indentation-set reproduce"

CUP="--preset T6.1 --n 482 --refine 1"                      # N = 1922; from the sphere T6.1 rests as a cup
DISC="--preset T6.1 --start-preset T3.3 --n 482 --refine 1"  # T6.1's biconcave discocyte (via T3.3's)
S7="--stretches 0um 1um 2um 3um 3.5um 4um 5um 6um 7um"      # where only F(3.5), F(7) matter

# One row per case: the inputs and the numbers the thesis's figures show.
tabulate() {
  local study=$1 tsv=$OUT/$1.tsv
  printf 'label\tn\tstart_preset\tbead_um\tcontact_um\trings\tpatch_particles\tk_con_N_per_m\tfree_axial_um\tfree_transverse_um\trest_axial_um\trest_transverse_um\trest_separation_um\tF3.5_pN\tF7_pN\taxial7_um\ttransverse7_um\tthickness7_um\twidth_max7_um\twidth_min7_um\tdao_F_at_axial7_pN\tratio_F7_over_dao\tE_stretch7_J\tE_area7_J\tE_bend7_J\tE_volume7_J\tE_con7_J\tmax_offset_nm\tconverged\tevaluations\trest_s\tstretch_s\n' > "$tsv"
  for_each_run "$study" "$tsv" stretch_row
}

# One row: label summary.json curve.csv
stretch_row() {
  local label=$1 s=$2 c=$3
    local at
    at=$(awk -F, 'NR == 1 { for (i = 1; i <= NF; ++i) col[$i] = i; next }
                  { s = $col["stretch_um"] + 0 }
                  s > 3.499 && s < 3.501 { f35 = $col["force_pN"] }
                  s > 6.999 && s < 7.001 { f7 = $col["force_pN"]; ax = $col["axial_um"]; tr = $col["transverse_um"]; th = $col["thickness_um"]; wx = ("width_max_um" in col) ? $col["width_max_um"] : "null"; wn = ("width_min_um" in col) ? $col["width_min_um"] : "null";
                                           e = $col["energy_stretch_J"] "\t" $col["energy_local_area_J"] "\t" $col["energy_bending_J"] "\t" $col["energy_volume_J"] "\t" $col["energy_bead_contact_J"] }
                  END { printf "%s\t%s\t%s\t%s\t%s\t%s\t%s\t%s", (f35 == "" ? "null" : f35), (f7 == "" ? "null" : f7), (ax == "" ? "null" : ax),
                               (tr == "" ? "null" : tr), (th == "" ? "null" : th), (wx == "" ? "null" : wx), (wn == "" ? "null" : wn),
                               (e == "" ? "null\tnull\tnull\tnull\tnull" : e) }' "$c")
    jq -r --arg l "$label" --arg at "$at" '
      def r(k): if . == null then "null" else (. * k | round) / k end;
      ($at | split("\t")) as $a |
      [ $l, .n, (.free_rest.start_preset // "none"), .contact.bead_diameter_um, (.contact_diameter_um|r(1000)), .contact.rings,
        .contact.plus.particles, (.contact.stiffness_N_per_m|r(100000)),
        (.free_rest.axial_um|r(1000)), (.free_rest.transverse_um|r(1000)),
        (.rest_axial_um|r(1000)), (.rest_transverse_um|r(1000)), (.rest_separation_um|r(1000)),
        ($a[0]|tonumber? // null|r(100)), ($a[1]|tonumber? // null|r(100)), ($a[2]|tonumber? // null|r(1000)),
        ($a[3]|tonumber? // null|r(1000)), ($a[4]|tonumber? // null|r(1000)), ($a[5]|tonumber? // null|r(1000)), ($a[6]|tonumber? // null|r(1000)),
        (if $a[2] == "null" then null else (($a[2]|tonumber) - 7.6165) / 0.016 end | r(10)),
        (if $a[2] == "null" then null else ($a[1]|tonumber) / ((($a[2]|tonumber) - 7.6165) / 0.016) end | r(1000)),
        $a[7], $a[8], $a[9], $a[10], $a[11],
        (.contact.max_attachment_offset_nm|r(1000)), .converged, .evaluations,
        (.rest_with_beads_wall_s|r(10)), (.stretch_wall_s|r(10)) ] | map(tostring) | @tsv' "$s"
}

study_base() {   # Fig. 6.6-6.8: T6.1 (cup from the sphere; biconcave via T3.3), full curves and energy per term
  printf '%s\t%s\n' disc "$DISC" cup "$CUP" | run_cases stretch base
}
study_sensitivity-kcon() {   # Sec. 6.2.3, Fig. 6.4: contact stiffness (factor x k_b / (edge x radius); thesis 1e18 m^-2 x k_b)
  { for f in 100 300 1000 3000 10000; do printf 'f%s\t%s --contact-factor %s %s\n' "$f" "$DISC" "$f" "$S7"; done
    printf 'thesis-9.9N_per_m\t%s --contact-stiffness 9.9N/m %s\n' "$DISC" "$S7"; } | run_cases stretch sensitivity-kcon
}
study_coefficients() {   # Sec. 6.3.2, Fig. 6.9: each coefficient 0.1x-10x, F at 3.5 and 7 um
  { printf 'base\t%s %s\n' "$DISC" "$S7"
    for k in k_L k_B k_A k_V; do for f in 0.1 0.3 3 10; do printf '%s-x%s\t%s --scale %s=%s %s\n' "$k" "$f" "$DISC" "$k" "$f" "$S7"; done; done
  } | run_cases stretch coefficients
}
study_beads() {   # Sec. 6.3.3, Fig. 6.10, 6.11: bead diameter 2.1-5 um
  for d in 2.1 3 4.12 5; do printf 'd%s\t%s --bead-diameter %sum %s\n' "$d" "$DISC" "$d" "$S7"; done | run_cases stretch beads
}
study_contact() {   # Sec. 6.3.4, Fig. 6.12: contact diameter 0.5-2 um (the ring count nearest each)
  for c in 0.5 1 1.5 2; do printf 'c%s\t%s --contact-diameter %sum %s\n' "$c" "$DISC" "$c" "$S7"; done | run_cases stretch contact
}
study_indentation-set() {   # Sec. 6.3.5, Fig. 6.13: the T4.1 indentation coefficients in stretching. At N = 1922 the
  # rest-with-beads search of T4.1 (k_con 5.6 N/m against T6.1's 0.01) did not finish in 900 s, so
  # this study runs at N = 482, with T6.1 at the same N beside it.
  # t41-n482: T4.1-3D from the sphere; the others from their preset start, T3.3's discocyte.
  { printf 't41-n482\t--preset T4.1-3D --start sphere --n 482 %s\n' "$S7"
    printf 't41-disc-n482\t--preset T4.1-3D --n 482 %s\n' "$S7"
    printf 't61-disc-n482\t--preset T6.1 --n 482 %s\n' "$S7"; } | run_cases stretch indentation-set
}
study_reproduce() {   # T6.1's force is ~0.6x Dao's: which readings of the model reproduce it (see stretching.md)
  { printf 'all-x2\t%s --scale k_L=2 --scale k_B=2 --scale k_A=2 --scale k_V=2 %s\n' "$DISC" "$S7"   # no 1/2 in every energy
    for f in 1.5 1.7 2; do printf 'k_L-x%s\t%s --scale k_L=%s %s\n' "$f" "$DISC" "$f" "$S7"; done
    printf 'c2-k_L-x1.5\t%s --contact-diameter 2um --scale k_L=1.5 %s\n' "$DISC" "$S7"; } | run_cases stretch reproduce
}

main "$@"
