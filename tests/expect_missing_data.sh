#!/usr/bin/env bash
# Checks how a test meets missing data: COMMAND, whose data the caller made missing, must fail
# naming it, and with SAMPLEMAP_ALLOW_MISSING_DATA=1 skip naming it.
#
#   expect_missing_data.sh TEXT -- COMMAND [ARGUMENT...]
#
# Without the variable COMMAND must end by itself with a failure (exit status 1 to 125, not 77)
# and say TEXT; with it, end with status 0 (GoogleTest) or 77 (a script) and say SKIPPED and
# TEXT.
set -euo pipefail
# shellcheck source=script_support.sh
source "$(dirname "$0")/script_support.sh"
(($# >= 3)) && [[ $2 == -- ]] || usage
text=$1
shift 2

rc=0
out=$(env -u SAMPLEMAP_ALLOW_MISSING_DATA "$@" 2>&1) || rc=$?
((rc >= 1 && rc <= 125 && rc != 77)) ||
    fail "without SAMPLEMAP_ALLOW_MISSING_DATA: exit status $rc, not a failure: $out"
grep -qF -- "$text" <<<"$out" || fail "without SAMPLEMAP_ALLOW_MISSING_DATA: '$text' not said: $out"

rc=0
out=$(SAMPLEMAP_ALLOW_MISSING_DATA=1 "$@" 2>&1) || rc=$?
((rc == 0 || rc == 77)) ||
    fail "with SAMPLEMAP_ALLOW_MISSING_DATA=1: exit status $rc, not a skip: $out"
grep -q SKIPPED <<<"$out" || fail "with SAMPLEMAP_ALLOW_MISSING_DATA=1: no SKIPPED line: $out"
grep -qF -- "$text" <<<"$out" || fail "with SAMPLEMAP_ALLOW_MISSING_DATA=1: '$text' not said: $out"
echo "missing data fails, and skips with SAMPLEMAP_ALLOW_MISSING_DATA=1: $text"
