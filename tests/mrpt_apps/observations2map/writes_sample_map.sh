#!/usr/bin/env bash
# MRPT's stock observations2map with share/samplemap/observations2map.ini and the plugin
# preloaded builds a CSampleBasedMap from MRPT's Malaga simplemap and writes a .samplemap that
# rawlog-reducer loads, the same map `rawlog-reducer reduce` learns with the .ini's options.
# Without the preload, observations2map builds no map and writes no .samplemap, and still
# succeeds (MRPT drops map classes it does not know without a word): the README says so.
#
#   writes_sample_map.sh RAWLOG_REDUCER LIBSAMPLEMAP.so OBSERVATIONS2MAP.ini WORK_DIR
#
# Missing observations2map (Debian package mrpt-apps) or data (mrpt-common): a failure, or a
# skip (exit status 77) with SAMPLEMAP_ALLOW_MISSING_DATA=1.
set -euo pipefail
# shellcheck source=../../script_support.sh
source "$(dirname "$0")/../../script_support.sh"
reducer=$1 plugin=$2 ini=$3 work_dir=$4
data="${MRPT_DATASETS_DIR:-/usr/share/mrpt/datasets}/malaga-cs-fac-building.simplemap.gz"
observations2map=$(command -v observations2map || true)
[[ -n $observations2map ]] || missing "observations2map not found (Debian package mrpt-apps)"
[[ -f $data ]] || missing "$data not found (Debian package mrpt-common)"
# LD_PRELOAD splits its value at spaces and colons.
[[ $plugin != *[[:space:]:]* ]] || fail "cannot preload a path with spaces or colons: $plugin"
json_number() { # KEY < JSON: the number of a top-level key of rawlog-reducer's --json output
    grep -o "\"$1\": *[-0-9.eE+]*" | head -n 1 | sed 's/.*: *//'
}

rm -rf "$work_dir"
mkdir -p "$work_dir/with" "$work_dir/without"
map="$work_dir/with/malaga_samplemap__mrpt_adapter__CSampleBasedMap_00"

# stdin from /dev/null: on an error MRPT's apps wait for a key press.
LD_PRELOAD="$plugin" "$observations2map" "$ini" "$data" "$work_dir/with/malaga" \
    </dev/null >"$work_dir/with.log" 2>&1 || fail "observations2map failed: $(tail -n 5 "$work_dir/with.log")"
[[ -f $map.samplemap ]] || fail "no $map.samplemap; wrote: $(ls "$work_dir/with")"
info=$("$reducer" info "$map.samplemap" --json) || fail "rawlog-reducer cannot load $map.samplemap"
points=$(json_number points <<<"$info")
((points > 0)) || fail "the map has no points: $info"
(($(wc -l <"$map""_points.txt") == points)) || fail "_points.txt and the .samplemap disagree"

# The same learning by rawlog-reducer: one pipeline, one map.
"$reducer" reduce "$data" --sigma 0.05 --reducer ic --size auto --optimisers fuzzy --seed 0 \
    -o "$work_dir/reference.samplemap" >/dev/null
reference=$("$reducer" info "$work_dir/reference.samplemap" --json)
for key in points log_likelihood squared_error_m2; do
    [[ $(json_number $key <<<"$info") == $(json_number $key <<<"$reference") ]] ||
        fail "$key: observations2map's map $(json_number $key <<<"$info"), rawlog-reducer's" \
            "$(json_number $key <<<"$reference")"
done

"$observations2map" "$ini" "$data" "$work_dir/without/malaga" </dev/null \
    >"$work_dir/without.log" 2>&1 || fail "observations2map without the plugin failed"
shopt -s nullglob
written=("$work_dir"/without/*)
((${#written[@]} == 0)) || fail "without the plugin observations2map wrote ${written[*]}"
echo "observations2map wrote a map of $points points with $(basename "$plugin") preloaded," \
    "the one rawlog-reducer learns; without it, nothing"
