#!/bin/sh
# Runs one UI test with settings of its own: QSettings (recent files, remembered body mappings,
# preferences) and QStandardPaths live in a fresh folder that is removed afterwards, so that no
# test reads what another (or the user's own Keypose Studio) left behind, and none writes into
# the user's configuration.
set -u
home=$(mktemp -d "${TMPDIR:-/tmp}/kp-ui-test.XXXXXX") || exit 1
export XDG_CONFIG_HOME="$home/config" XDG_DATA_HOME="$home/data" XDG_CACHE_HOME="$home/cache"
"$@"
status=$?
rm -rf "$home"
exit $status
