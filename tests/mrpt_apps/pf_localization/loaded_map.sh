#!/usr/bin/env bash
# Stock pf-localization on a learned map given by file= while map_file= names the demo's
# .simplemap, as users write it: pf-localization fills every map from map_file=, and the loaded
# CSampleBasedMap must ignore that (one notice) and localise on the file's points.
#
#   loaded_map.sh --work-dir DIR --preload LIBSAMPLEMAP.so --reducer RAWLOG_REDUCER
#                 [--expect "X Y PHI_DEG"] [--data-dir DIR] [--pf-localization EXE]
#                 [--map-file none] [--on-insert append]
#
# The map is learned by rawlog-reducer from the demo's simplemap with the options of
# sample_based_map.ini; DIR/run holds the pf-localization run (see run_pf_localization.sh).
# Passes when the run converges (at --expect), the map pf-localization saved holds exactly the
# file's points, and the notice was given once. With --map-file none, map_file= stays empty:
# nothing is inserted, and no notice may appear. With --on-insert append the map learns the
# inserted simplemap, the one the file was learned from, and adds none of those points, which
# it holds already: the saved map must still be exactly the file's, with no notice.
# Exit status: 0 passed, 1 failed, 77 skipped.
set -euo pipefail

here=$(cd "$(dirname "$0")" && pwd)
work_dir="" preload="" reducer="" notices_expected=1 on_insert="" data_dir="${MRPT_DATASETS_DIR:-/usr/share/mrpt/datasets}"
pass=()

# shellcheck source=../../script_support.sh
source "$here/../../script_support.sh"
while (($#)); do
    (($# >= 2)) || usage
    case "$1" in
    --work-dir) work_dir=$2 ;;
    --preload) preload=$2 ;;
    --reducer) reducer=$2 ;;
    --data-dir) data_dir=$2 pass+=("$1" "$2") ;;
    --expect | --pf-localization) pass+=("$1" "$2") ;;
    --map-file) notices_expected=0 pass+=("$1" "$2") ;;
    --on-insert)
        [[ $2 == append ]] || usage
        on_insert="on_insert=$2" notices_expected=0
        ;;
    *) usage ;;
    esac
    shift 2
done
[[ -n $work_dir && -n $preload && -n $reducer ]] || usage
simplemap="$data_dir/localization_demo.simplemap.gz"
[[ -f $simplemap ]] || missing "$simplemap not found (Debian package mrpt-common)"

rm -rf "$work_dir"
mkdir -p "$work_dir"
work_dir=$(cd "$work_dir" && pwd)
map="$work_dir/demo.samplemap"
"$reducer" reduce "$simplemap" --sigma 0.05 --reducer gbs --resolution 0.05 --seed 0 \
    -o "$map" --export txt >/dev/null
[[ $map != *$'\n'* ]] || fail "cannot write a path with a line break into an .ini: $map"
cat >"$work_dir/loaded_map.ini" <<INI
[MetricMap]
CSampleBasedMap_count=1

[MetricMap_CSampleBasedMap_00_creationOpts]
file=$map
$on_insert

[MetricMap_CSampleBasedMap_00_likelihoodOpts]
sigma=0.20
decimation=10
outlier_weight=0.05
INI

rc=0
"$here/run_pf_localization.sh" --map "$work_dir/loaded_map.ini" --work-dir "$work_dir/run" \
    --preload "$preload" "${pass[@]}" || rc=$?
((rc == 0)) || exit "$rc"

shopt -s nullglob
saved=("$work_dir"/run/*_000_*/map*CSampleBasedMap_00_points.txt)
((${#saved[@]} == 1)) || fail "pf-localization saved no CSampleBasedMap (in $work_dir/run)"
cmp -s "${saved[0]}" "$work_dir/demo.txt" ||
    fail "the map pf-localization used is not the file's: ${saved[0]} differs from $work_dir/demo.txt"
[[ -f ${saved[0]%_points.txt}.samplemap ]] || fail "no .samplemap beside ${saved[0]}"
notices=$(grep -c 'inserted scans are ignored' "$work_dir/run/pf-localization.log" || true)
((notices == notices_expected)) ||
    fail "expected $notices_expected notice(s) of ignored insertions, got $notices"
echo "pf-localization localised on the loaded map: $(wc -l <"$work_dir/demo.txt") points, as" \
    "in the file"
