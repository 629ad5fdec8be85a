#!/usr/bin/env bash
# MRPT's stock rawlog-edit reads a .samplemap only with the plugin loaded (-p): the archive's
# class is registered by libsamplemap.so, and without it rawlog-edit cannot deserialise it.
#
#   plugin_reads_maps.sh RAWLOG_REDUCER LIBSAMPLEMAP.so WORK_DIR
#
# The map is made from MRPT's Malaga simplemap (Debian's mrpt-common). Missing rawlog-edit or
# data: a failure, or a skip (exit status 77) with SAMPLEMAP_ALLOW_MISSING_DATA=1.
set -euo pipefail
# shellcheck source=../../script_support.sh
source "$(dirname "$0")/../../script_support.sh"
reducer=$1 plugin=$2 work_dir=$3
data="${MRPT_DATASETS_DIR:-/usr/share/mrpt/datasets}/malaga-cs-fac-building.simplemap.gz"
rawlog_edit=$(command -v rawlog-edit || true)
[[ -n $rawlog_edit ]] || missing "rawlog-edit not found (Debian package mrpt-apps)"
[[ -f $data ]] || missing "$data not found (Debian package mrpt-common)"

rm -rf "$work_dir"
mkdir -p "$work_dir"
map="$work_dir/malaga.samplemap"
"$reducer" reduce "$data" --method gbs -o "$map" >/dev/null

# stdin from /dev/null: on an error MRPT's apps wait for a key press.
with=$("$rawlog_edit" -p "$plugin" --info -i "$map" </dev/null 2>&1) ||
    fail "rawlog-edit -p failed: $with"
grep -q "Overall number of objects *: 1$" <<<"$with" || fail "rawlog-edit -p did not read the map: $with"
without=$("$rawlog_edit" --info -i "$map" </dev/null 2>&1 || true)
grep -q "CSampleBasedMap' which is not registered" <<<"$without" ||
    fail "without the plugin rawlog-edit should not know the class: $without"
echo "rawlog-edit reads the map with -p $(basename "$plugin") and refuses it without"
