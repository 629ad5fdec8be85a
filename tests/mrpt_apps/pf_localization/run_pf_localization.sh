#!/usr/bin/env bash
# Runs MRPT's stock pf-localization on MRPT's localization_demo dataset with one map block and
# reports the final pose estimate and how tightly the particles gather around it.
#
#   run_pf_localization.sh --map BLOCK.ini | --config FULL.ini  --work-dir DIR [--preload LIB.so]
#                          [--data-dir DIR] [--pf-localization EXE] [--map-file none|FILE]
#                          [--max-spread-xy M]
#                          [--max-spread-phi DEG] [--expect "X Y PHI_DEG" [--tolerance "M DEG"]]
#                          [--expect-error TEXT] [--expect-end any] [--log-dir DIR2]
#                          [--scene-frequency N]
#
# BLOCK.ini holds the [MetricMap] sections (points_map.ini, sample_based_map.ini); it is appended
# to localization_demo.ini, whose @...@ paths are filled in here. FULL.ini is a complete
# configuration used as it is (share/samplemap/pf-localization-demo.ini), run inside DIR. DIR is emptied first and then
# holds config.ini, pf-localization.log and result.txt (one line: x y phi_deg spread_xy
# spread_phi_deg particles seconds). --map-file none leaves map_file= of localization_demo.ini
# empty, so pf-localization fills no map from the demo's simplemap; --map-file FILE gives it
# FILE instead of the demo's simplemap. LIB.so is loaded into pf-localization with LD_PRELOAD,
# which has no plugin option of its own.
#
# The data are found at run time: --data-dir, else $MRPT_DATASETS_DIR, else Debian's
# /usr/share/mrpt/datasets; the program: --pf-localization, else $PF_LOCALIZATION, else the PATH.
# Missing data or program: a failure, or a skip (exit status 77) with
# SAMPLEMAP_ALLOW_MISSING_DATA=1.
#
# The final estimate is the mean pf-localization prints after the last step (SE(2) mean of the
# weighted particles). The spread is computed from the particles it saves after that step:
# spread_xy = sqrt(var x + var y) in m, spread_phi = the weighted deviation of the heading from
# the mean heading, in degrees. Converged means both are within the limits (0.25 m, 5 degrees).
# --expect also requires the final pose within --tolerance (default 0.3 m, 5 degrees) of X Y PHI.
# --expect-error is for maps that cannot be used: the run must end by itself (any exit status,
# but neither a signal such as SIGABRT nor the 300 s timeout), and its output must hold TEXT
# on exactly one line and no "terminate called"; convergence is not asked for. --expect-end any
# asks for that orderly end alone, whatever the output says. In both, pf-localization's exit
# status is written to DIR/status. --log-dir puts pf-localization's own outputs (logOutput_dir)
# in DIR2 rather than in DIR, e.g. on a full disk; --scene-frequency sets 3DSceneFrequency
# (-1: pf-localization writes no particles or scenes, which it cannot survive failing to write).
# Exit status: 0 converged (and as expected), 1 otherwise or the run failed, 77 skipped.
set -euo pipefail

here=$(cd "$(dirname "$0")" && pwd)
map_block="" full_config="" work_dir="" preload="" data_dir="${MRPT_DATASETS_DIR:-/usr/share/mrpt/datasets}"
pf_exe="${PF_LOCALIZATION:-}" map_file_choice="" max_spread_xy=0.25 max_spread_phi=5 expect="" tolerance="0.3 5"
expect_error="" expect_end="" log_dir="" scene_frequency=37

# shellcheck source=../../script_support.sh
source "$here/../../script_support.sh"
while (($#)); do
    (($# >= 2)) || usage
    case "$1" in
    --map) map_block=$2 ;;
    --config) full_config=$2 ;;
    --work-dir) work_dir=$2 ;;
    --preload) preload=$2 ;;
    --data-dir) data_dir=$2 ;;
    --pf-localization) pf_exe=$2 ;;
    --map-file) map_file_choice=$2 ;;
    --max-spread-xy) max_spread_xy=$2 ;;
    --max-spread-phi) max_spread_phi=$2 ;;
    --expect) expect=$2 ;;
    --tolerance) tolerance=$2 ;;
    --expect-error) expect_error=$2 ;;
    --expect-end)
        [[ $2 == any ]] || usage
        expect_end=$2
        ;;
    --log-dir) log_dir=$2 ;;
    --scene-frequency) scene_frequency=$2 ;;
    *) usage ;;
    esac
    shift 2
done
[[ -n $work_dir && (-n $map_block || -n $full_config) ]] || usage
[[ -z $map_block || -z $full_config ]] || usage
input=${map_block:-$full_config}
[[ -f $input ]] || { echo "configuration '$input' not found" >&2; exit 1; }

if [[ -z $pf_exe ]]; then
    pf_exe=$(command -v pf-localization || true)
    [[ -n $pf_exe ]] || missing "pf-localization not found (Debian package mrpt-apps)"
fi
[[ -x $pf_exe ]] || missing "pf-localization '$pf_exe' is not an executable"
map_file="$data_dir/localization_demo.simplemap.gz"
[[ -z $map_file_choice || $map_file_choice == none ]] || map_file=$map_file_choice
rawlog_file="$data_dir/localization_demo.rawlog"
for f in "$map_file" "$rawlog_file"; do
    [[ -f $f ]] || missing "$f not found (Debian package mrpt-common, or set MRPT_DATASETS_DIR)"
done
map_file=$(cd "$(dirname "$map_file")" && pwd)/$(basename "$map_file")  # pf-localization runs in DIR
if [[ -n $preload ]]; then
    [[ -f $preload ]] || fail "library to preload '$preload' not found"
    # LD_PRELOAD splits its value at spaces and colons.
    [[ $preload != *[[:space:]:]* ]] || fail "cannot preload a path with spaces or colons: $preload"
    preload=$(cd "$(dirname "$preload")" && pwd)/$(basename "$preload")
fi

rm -rf "$work_dir"
mkdir -p "$work_dir"
work_dir=$(cd "$work_dir" && pwd)
config="$work_dir/config.ini"
log="$work_dir/pf-localization.log"

if [[ -n $full_config ]]; then
    cp "$full_config" "$config"
else
    # Literal substitution: the paths may hold characters that sed would read as syntax.
    [[ $map_file_choice != none ]] || map_file=""
    awk -v map="$map_file" -v rawlog="$rawlog_file" -v prefix="${log_dir:-$work_dir}/LOG" \
        -v frequency="$scene_frequency" '
        function put(key, value) {
            while ((i = index($0, key)) > 0) $0 = substr($0, 1, i - 1) value substr($0, i + length(key))
        }
        { put("@MAP_FILE@", map); put("@RAWLOG_FILE@", rawlog); put("@LOG_PREFIX@", prefix) }
        /^3DSceneFrequency=/ { $0 = "3DSceneFrequency=" frequency }
        { print }
    ' "$here/localization_demo.ini" >"$config"
    {
        echo
        cat "$map_block"
    } >>"$config"
fi

# stdin from /dev/null: on an error pf-localization waits for a key press.
start=$(date +%s.%N)
rc=0
(
    cd "$work_dir"
    if [[ -n $preload ]]; then export LD_PRELOAD="$preload"; fi
    exec timeout 300 "$pf_exe" "$config" </dev/null
) >"$log" 2>&1 || rc=$?
seconds=$(awk -v a="$start" -v b="$(date +%s.%N)" 'BEGIN { printf "%.2f", b - a }')
echo "$rc" >"$work_dir/status"
if [[ -n $expect_error || -n $expect_end ]]; then
    ((rc != 124)) || fail "pf-localization did not end within 300 s (log: $log)"
    # A shell reports a program ended by signal N as status 128 + N; pf-localization's own
    # error exit is 255.
    ((rc <= 128 || rc == 255)) || fail "pf-localization ended by signal $((rc - 128)) (log: $log)"
    ! grep -q 'terminate called' "$log" || fail "an exception escaped into a thread (log: $log)"
    echo "pf-localization ended with status $rc after ${seconds} s"
    [[ -n $expect_error ]] || exit 0
    lines=$(grep -cF -- "$expect_error" "$log" || true)
    ((lines == 1)) || fail "'$expect_error' is on $lines lines, not one (log: $log)"
    echo "saying:"
    grep -F -- "$expect_error" "$log"
    exit 0
fi
if ((rc != 0)); then
    tail -n 20 "$log" >&2
    fail "pf-localization exited with status $rc after ${seconds} s (log: $log)"
fi

# A map class that is not registered (plugin not loaded) is dropped without an error, and the
# filter then runs on no map at all.
maps=$(sed -n 's/.*Showing next the \([0-9]*\) internal maps.*/\1/p' "$log" | head -n 1)
[[ ${maps:-0} -ge 1 ]] || fail "pf-localization built no metric map from $(basename "$input")\
 (is the map class registered? a plugin needs --preload) (log: $log)"

# "PDF estimation: (x,y,phi deg), ESS (B.R.)= e tr(cov): t", once per step.
steps=$(grep -c 'PDF estimation: (' "$log" || true)
((steps > 0)) || fail "no 'PDF estimation' line in $log"
read -r x y phi < <(grep 'PDF estimation: (' "$log" | tail -n 1 |
    sed 's/.*PDF estimation: (\([^,]*\),\([^,]*\),\([^d]*\)deg).*/\1 \2 \3/')
last=$(printf '%05d' $((steps - 1)))
shopt -s nullglob
found=("$work_dir"/*_000_*/particles/particles_"$last".txt)
particles=${found[0]:-}
[[ -n $particles ]] || fail "no particles_$last.txt after the last step (3DSceneFrequency must\
 divide the number of steps, $steps)"

# Weighted spread around the printed mean; the log-weights are shifted by their maximum first.
read -r count spread_xy spread_phi < <(awk -v mx="$x" -v my="$y" -v mphi="$phi" '
    /^%/ { next }
    { n++; px[n] = $1; py[n] = $2; pphi[n] = $3; lw[n] = $4; if (n == 1 || $4 > top) top = $4 }
    END {
        pi = atan2(0, -1); m = mphi * pi / 180
        for (i = 1; i <= n; i++) {
            w = exp(lw[i] - top); sw += w
            d = pphi[i] - m; d = atan2(sin(d), cos(d))
            vxy += w * ((px[i] - mx) ^ 2 + (py[i] - my) ^ 2); vphi += w * d * d
        }
        printf "%d %.4f %.3f\n", n, sqrt(vxy / sw), sqrt(vphi / sw) * 180 / pi
    }' "$particles")

echo "$x $y $phi $spread_xy $spread_phi $count $seconds" >"$work_dir/result.txt"
echo "$(basename "$input"): final pose x=$x y=$y phi=${phi} deg after $steps steps;" \
    "spread ${spread_xy} m, ${spread_phi} deg over $count particles; ${seconds} s"
awk -v a="$spread_xy" -v b="$spread_phi" -v ma="$max_spread_xy" -v mb="$max_spread_phi" \
    'BEGIN { exit !(a <= ma && b <= mb) }' ||
    fail "not converged: spread ${spread_xy} m / ${spread_phi} deg, limits $max_spread_xy m /" \
        "$max_spread_phi deg (log: $log)"
echo "converged (spread limits $max_spread_xy m, $max_spread_phi deg)"

if [[ -n $expect ]]; then
    "$here/pose_difference.sh" "$x $y $phi" "$expect" "$tolerance" ||
        fail "final pose $x $y $phi is not the expected $expect (tolerance $tolerance)"
fi
