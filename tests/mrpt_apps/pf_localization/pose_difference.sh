#!/usr/bin/env bash
# pose_difference.sh "X1 Y1 PHI1_DEG" "X2 Y2 PHI2_DEG" "MAX_M MAX_DEG"
# Prints the distance and the heading difference (wrapped to [-180, 180]) of two 2-D poses and
# exits 0 when both are within the limits, 1 otherwise.
set -euo pipefail
(($# == 3)) || { sed -n '2p' "$0" | sed 's/^# //' >&2; exit 1; }
awk -v a="$1" -v b="$2" -v lim="$3" 'BEGIN {
    if (split(a, p, " ") != 3 || split(b, q, " ") != 3 || split(lim, l, " ") != 2) {
        print "expected poses \"X Y PHI_DEG\" and limits \"M DEG\"" > "/dev/stderr"; exit 1
    }
    d = sqrt((p[1] - q[1]) ^ 2 + (p[2] - q[2]) ^ 2)
    h = p[3] - q[3]; while (h > 180) h -= 360; while (h < -180) h += 360
    ok = d <= l[1] && (h < 0 ? -h : h) <= l[2]
    printf "poses (%s) and (%s) differ by %.3f m and %.2f deg (limits %s m, %s deg): %s\n",
           a, b, d, h, l[1], l[2], ok ? "within" : "OUTSIDE"
    exit !ok
}'
