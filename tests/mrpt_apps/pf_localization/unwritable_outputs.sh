#!/usr/bin/env bash
# Stock pf-localization saving the map onto a full disk (a 64 KiB tmpfs, filled first); once on
# MRPT's own CSimplePointsMap (points_map.ini), once on a CSampleBasedMap
# (sample_based_map.ini). The sample-based map's save fails inside pf-localization's thread: it
# must say so in one line, and the run must end as the points map's run ends (same exit
# status; no signal, no "terminate called"). pf-localization writes no particles or scenes here
# (3DSceneFrequency=-1), and its own output folders exist: it aborts itself, whatever the map,
# when it cannot make those or create a file (so a read-only disk is observations2map's test
# only, and pf-localization empties its folder first, so nothing can be put in the map's way).
#
#   unwritable_outputs.sh --disk full --preload LIBSAMPLEMAP.so --work-dir DIR
#                         [--pf-localization EXE]
#
# Mounting the tmpfs needs root (CAP_SYS_ADMIN): without it, a failure, or a skip (exit status
# 77) with SAMPLEMAP_ALLOW_MISSING_DATA=1.
# Exit status: 0 passed, 1 failed, 77 skipped.
set -euo pipefail

here=$(cd "$(dirname "$0")" && pwd)
work_dir="" preload="" kind="" pass=()

# shellcheck source=../../script_support.sh
source "$here/../../script_support.sh"
while (($#)); do
    (($# >= 2)) || usage
    case "$1" in
    --work-dir) work_dir=$2 ;;
    --preload) preload=$2 ;;
    --disk) kind=$2 ;;
    --pf-localization) pass+=("$1" "$2") ;;
    *) usage ;;
    esac
    shift 2
done
[[ -n $work_dir && -n $preload && $kind == full ]] || usage

mkdir -p "$work_dir"
work_dir=$(cd "$work_dir" && pwd)
disk="$work_dir/disk"
# pf-localization's own output folders (logOutput_dir, repetition 0, 100000 particles).
mount_unwritable_disk full "$disk" {points,sample}/LOG_000_0100000/{particles,3D}

"$here/run_pf_localization.sh" --map "$here/points_map.ini" --work-dir "$work_dir/points" \
    --log-dir "$disk/points" --scene-frequency -1 --expect-end any "${pass[@]}"
"$here/run_pf_localization.sh" --map "$here/sample_based_map.ini" \
    --work-dir "$work_dir/sample" --log-dir "$disk/sample" --scene-frequency -1 --preload "$preload" \
    --expect-error "CSampleBasedMap: saving the map failed: " "${pass[@]}"
points_status=$(cat "$work_dir/points/status") sample_status=$(cat "$work_dir/sample/status")
((points_status == sample_status)) ||
    fail "pf-localization ended with status $sample_status on CSampleBasedMap but" \
        "$points_status on CSimplePointsMap (logs in $work_dir)"
echo "both runs ended with status $points_status on the $kind disk"
