# Shared by the tests' scripts (sourced, not run): their usage text, skipping and failing, each
# the same way.

# Prints the script's usage block (its header from "#   NAME.sh " to the next "#" line).
usage() {
    sed -n '/^#   [a-z_]*\.sh /,/^#$/s/^# \{0,3\}//p' "$0" >&2
    exit 1
}

# A SKIPPED line and exit status 77, which ctest reports as skipped.
skip() {
    echo "SKIPPED: $*"
    exit 77
}

fail() {
    echo "FAILED: $*" >&2
    exit 1
}
