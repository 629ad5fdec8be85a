#!/usr/bin/env bash
# Localises on MRPT's localization_demo twice with stock pf-localization — on MRPT's points map
# and on samplemap's CSampleBasedMap, loaded with LD_PRELOAD — and requires both runs to converge
# and their final poses to agree.
#
#   compare_maps.sh --work-dir DIR --preload LIBSAMPLEMAP.so [--tolerance "M DEG"]
#                   [--expect "X Y PHI_DEG"] [--reference BLOCK.ini] [--candidate BLOCK.ini]
#                   [--data-dir DIR] [--pf-localization EXE]
#
# --tolerance defaults to "0.3 5" (0.3 m and 5 degrees); the map blocks to points_map.ini and
# sample_based_map.ini beside this script. --expect checks the reference run's pose first, so
# that a reference that went astray is reported as such. DIR/reference and DIR/candidate hold
# the two runs (see run_pf_localization.sh). Exit status: 0 agreed, 1 otherwise, 77 skipped.
set -euo pipefail

here=$(cd "$(dirname "$0")" && pwd)
work_dir="" preload="" tolerance="0.3 5" expect=()
reference="$here/points_map.ini" candidate="$here/sample_based_map.ini"
pass=()

# shellcheck source=../../script_support.sh
source "$here/../../script_support.sh"
while (($#)); do
    (($# >= 2)) || usage
    case "$1" in
    --work-dir) work_dir=$2 ;;
    --preload) preload=$2 ;;
    --tolerance) tolerance=$2 ;;
    --expect) expect=(--expect "$2") ;;
    --reference) reference=$2 ;;
    --candidate) candidate=$2 ;;
    --data-dir | --pf-localization) pass+=("$1" "$2") ;;
    *) usage ;;
    esac
    shift 2
done
[[ -n $work_dir && -n $preload ]] || usage

run() {
    local rc=0
    "$here/run_pf_localization.sh" "$@" "${pass[@]}" || rc=$?
    ((rc != 77)) || exit 77
    ((rc == 0)) || { echo "FAILED: the run with $(basename "$2") failed" >&2; exit 1; }
}
run --map "$reference" --work-dir "$work_dir/reference" "${expect[@]}"
run --map "$candidate" --work-dir "$work_dir/candidate" --preload "$preload"

read -r rx ry rphi _ <"$work_dir/reference/result.txt"
read -r cx cy cphi _ <"$work_dir/candidate/result.txt"
"$here/pose_difference.sh" "$cx $cy $cphi" "$rx $ry $rphi" "$tolerance" ||
    { echo "FAILED: the two maps localise the robot at different poses" >&2; exit 1; }
