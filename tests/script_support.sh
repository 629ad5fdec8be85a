# Shared by the tests' scripts (sourced, not run): their usage text, missing data or programs,
# and failing, each the same way.

# Prints the script's usage block (its header from "#   NAME.sh " to the next "#" line).
usage() {
    sed -n '/^#   [a-z_]*\.sh /,/^#$/s/^# \{0,3\}//p' "$0" >&2
    exit 1
}

fail() {
    echo "FAILED: $*" >&2
    exit 1
}

# A dataset or program the test needs is missing: a failure, so that a passing suite has run
# every test, or with SAMPLEMAP_ALLOW_MISSING_DATA=1 a SKIPPED line and exit status 77, which
# ctest reports as skipped.
missing() {
    if [[ ${SAMPLEMAP_ALLOW_MISSING_DATA:-} == 1 ]]; then
        echo "SKIPPED: $*"
        exit 77
    fi
    fail "$* (SAMPLEMAP_ALLOW_MISSING_DATA=1 skips instead)"
}
