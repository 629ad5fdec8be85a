#!/usr/bin/env bash
# MRPT's stock observations2map writing its maps where they cannot be written: a full disk (a
# 64 KiB tmpfs, filled first) or a read-only one (a tmpfs mounted read-only, which even root
# cannot write); once with MRPT's own CSimplePointsMap, once with a CSampleBasedMap (the
# plugin preloaded). The sample-based map's save fails: it must say so in one line, and the
# run must end as the points map's run ends (same exit status; no signal, no "terminate
# called").
#
#   unwritable_outputs.sh --disk full|read-only --preload LIBSAMPLEMAP.so --work-dir DIR
#
# Missing observations2map (Debian package mrpt-apps) or data (mrpt-common), or no right to
# mount a tmpfs (root): a failure, or a skip (exit status 77) with SAMPLEMAP_ALLOW_MISSING_DATA=1.
# Exit status: 0 passed, 1 failed, 77 skipped.
set -euo pipefail
# shellcheck source=../../script_support.sh
source "$(dirname "$0")/../../script_support.sh"
work_dir="" preload="" kind=""
while (($#)); do
    (($# >= 2)) || usage
    case "$1" in
    --work-dir) work_dir=$2 ;;
    --preload) preload=$2 ;;
    --disk) kind=$2 ;;
    *) usage ;;
    esac
    shift 2
done
[[ -n $work_dir && -n $preload && ($kind == full || $kind == read-only) ]] || usage
data="${MRPT_DATASETS_DIR:-/usr/share/mrpt/datasets}/malaga-cs-fac-building.simplemap.gz"
observations2map=$(command -v observations2map || true)
[[ -n $observations2map ]] || missing "observations2map not found (Debian package mrpt-apps)"
[[ -f $data ]] || missing "$data not found (Debian package mrpt-common)"
# LD_PRELOAD splits its value at spaces and colons.
[[ $preload != *[[:space:]:]* ]] || fail "cannot preload a path with spaces or colons: $preload"

disk="$work_dir/disk"
mount_unwritable_disk "$kind" "$disk"
cat >"$work_dir/points.ini" <<'INI'
[MappingApplication]
CSimplePointsMap_count=1
INI
cat >"$work_dir/sample.ini" <<'INI'
[MappingApplication]
CSampleBasedMap_count=1

[MappingApplication_CSampleBasedMap_00_learningOpts]
reducer=gbs
resolution=0.2
INI

run() { # NAME [LD_PRELOAD]: observations2map with NAME.ini onto the disk; prints its status
    local rc=0
    LD_PRELOAD="${2:-}" timeout 300 "$observations2map" "$work_dir/$1.ini" "$data" "$disk/$1" \
        </dev/null >"$work_dir/$1.log" 2>&1 || rc=$?
    ((rc != 124)) || fail "observations2map did not end within 300 s (log: $work_dir/$1.log)"
    # A program ended by signal N gives status 128 + N; an MRPT app's own error exit is 255.
    ((rc <= 128 || rc == 255)) ||
        fail "observations2map ended by signal $((rc - 128)) (log: $work_dir/$1.log)"
    ! grep -q 'terminate called' "$work_dir/$1.log" ||
        fail "an exception escaped (log: $work_dir/$1.log)"
    echo "$rc"
}
points_status=$(run points)
sample_status=$(run sample "$preload")
said=$(grep -c 'CSampleBasedMap: saving the map failed: ' "$work_dir/sample.log" || true)
((said == 1)) || fail "the failed save is on $said lines, not one (log: $work_dir/sample.log)"
((points_status == sample_status)) ||
    fail "observations2map ended with status $sample_status on CSampleBasedMap but" \
        "$points_status on CSimplePointsMap (logs in $work_dir)"
echo "observations2map ended with status $points_status on the $kind disk with either map, saying:"
grep 'CSampleBasedMap: saving the map failed: ' "$work_dir/sample.log"
