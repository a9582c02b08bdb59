#!/usr/bin/env bash
# The continuum moduli of every preset (docs/studies/moduli.md, section 4), one command:
#   bash docs/studies/moduli.sh [EXTRA erythro moduli FLAGS, e.g. --scaling divide_by_n]
# Environment: ERYTHRO (default build/release/erythro). Prints two markdown tables (3D, 2D) on
# stdout, one row per preset at its own N. Needs jq.
set -euo pipefail
ERYTHRO=${ERYTHRO:-build/release/erythro}
presets=$("$ERYTHRO" presets | awk '/^[^ ]/ { print $1 }')

# row JSON KEY...: "| preset | N | value | ..." with 4 significant digits ("-" where null)
row() {
  local j=$1; shift
  jq -r --args '[.preset, .n] + [.physical_moduli as $m | $ARGS.positional[] | split(".") as $p | $m | getpath($p)
                | if . == null then "-" else . end] | @tsv' "$@" <<< "$j" |
    awk -F'\t' '{ printf "| %s | %s |", $1, $2; for (i = 3; i <= NF; i++) printf($i == "-" ? " - |" : " %.4g |", $i); print "" }'
}

echo "| preset | N | mu (uN/m) | K (N/m) | K_L (N/m) | K_A (N/m) | Y (uN/m) | nu | kappa (J) | kappa_G (J) | beta_V (Pa) | Y r^2/kappa |"
echo "|---|---|---|---|---|---|---|---|---|---|---|---|"
for p in $presets; do
  j=$("$ERYTHRO" moduli --preset "$p" "$@")
  [[ $(jq .dim <<< "$j") == 3 ]] || continue
  row "$j" shear_modulus_uN_per_m.value area_modulus_N_per_m.value area_modulus_springs_N_per_m.value \
    area_modulus_local_area_N_per_m.value young_modulus_2d_uN_per_m.value poisson_ratio.value bending_modulus_J.value \
    gaussian_modulus_J.value volume_stiffness_Pa.value fvk_number.value
done
echo
echo "| preset | N | l0 (um) | K_l (N) | B (J m) | beta_A (N/m) | A_ref (um^2) |"
echo "|---|---|---|---|---|---|---|"
for p in $presets; do
  j=$("$ERYTHRO" moduli --preset "$p" "$@")
  [[ $(jq .dim <<< "$j") == 2 ]] || continue
  row "$j" reference.mean_link_length_um line_stretch_modulus_N.value line_bending_modulus_J_m.value \
    section_area_stiffness_N_per_m.value reference.A_ref_um2
done
