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

# Mounts at DIR (made empty first) a 64 KiB tmpfs that cannot be written: KIND full (filled to
# the last byte) or read-only (remounted so, which even root cannot write), after making the
# folders named by the further arguments in it; unmounted when the script exits. Mounting
# needs root: without it, missing().
mount_unwritable_disk() {
    local kind=$1 dir=$2
    shift 2
    if mountpoint -q "$dir" 2>/dev/null; then umount "$dir"; fi
    rm -rf "$dir"
    mkdir -p "$dir"
    mount -t tmpfs -o size=64k tmpfs "$dir" 2>/dev/null ||
        missing "cannot mount a tmpfs at $dir (needs root)"
    # shellcheck disable=SC2064 # the folder is known now
    trap "umount '$dir'" EXIT
    local folder
    for folder in "$@"; do mkdir -p "$dir/$folder"; done
    case "$kind" in
    full) head -c 1M /dev/zero >"$dir/filler" 2>/dev/null || true ;; # ENOSPC: full
    read-only) mount -o remount,ro "$dir" ;;
    *) fail "mount_unwritable_disk: KIND must be full or read-only, not '$kind'" ;;
    esac
}
