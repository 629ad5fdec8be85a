#!/usr/bin/env bash
# Runs a command that reads data files only when they all exist; a missing one is missing data
# (see ../script_support.sh), named before the command runs.
#
#   with_data.sh FILE... -- COMMAND [ARGUMENT...]
#
set -euo pipefail
# shellcheck source=../script_support.sh
source "$(dirname "$0")/../script_support.sh"
while (($#)) && [[ $1 != -- ]]; do
    [[ -f $1 ]] || missing "$1 not found"
    shift
done
(($# >= 2)) || usage
shift
exec "$@"
