#!/usr/bin/env bash
# Sorts validation rows (markdown table lines, as the tests write them to
# $SHIZUKU_VALIDATION_REPORT) into the order docs/validation.md lists them, the order the cases
# are described in calibration.md, whatever order the tests finished in (ctest -j): by group; a
# drop's Young-Laplace, shape, cap and puddle rows together, the cohesive liquid's before the
# relaxing one's and that before the long-range one's, by target angle and then Bond number; the cohesive liquid's sliding onsets,
# kinetic sweeps and ensembles before the relaxing one's; otherwise in the order written.
# Usage: bash scripts/validation_sort.sh build/validation-rows.md > sorted.md
set -euo pipefail
awk -F' [|] ' -v OFS='\t' '
  BEGIN { split("resolution liquid young-laplace relaxing long-range material sliding k_ca kinetic", order, " ")
          for (i in order) rank[order[i]] = i }
  { g = substr($1, 3); r = rank[g]; if (g == "shape" || g == "spherical-cap" || g == "puddle") r = rank["young-laplace"]
    if (g ~ /^material/) r = rank["material"]; if (g ~ /^sliding/) r = rank["sliding"]; if (g ~ /^k_ca/) r = rank["k_ca"]
    if (g ~ /^kinetic/) r = rank["kinetic"]; if (r == "") r = 9
    # the incline sweeps first (the cohesive one, then the relaxing one), then the ensembles
    if (r == rank["kinetic"]) liquid = 2 * (g ~ /ensemble/) + ($2 ~ /relaxing/); else liquid = 0
    if (r == rank["material"]) liquid = ($2 ~ /^relaxing/) + 2 * ($2 ~ /^long-range/)
    if (r == rank["sliding"]) liquid = ($2 ~ /relaxing/)  # the cohesive onsets first
    angle = 0; bo = 0
    if (r == rank["young-laplace"]) {
      liquid = ($2 ~ /^relaxing/) + 2 * ($2 ~ /^long-range/)
      if (match($2, /target [0-9.]+ deg/)) angle = substr($2, RSTART + 7, RLENGTH - 11) + 0
      if (match($2, /Bo [0-9.]+/)) bo = substr($2, RSTART + 3, RLENGTH - 3) + 0
    }
    print r, liquid, angle, bo, NR, $0 }' "$@" |
  sort -t$'\t' -k1,1n -k2,2n -k3,3n -k4,4n -k5,5n | cut -f6-
