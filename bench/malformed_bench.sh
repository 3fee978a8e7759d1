#!/usr/bin/env bash
# The malformed-file corpus (tests/malformed/README.md) with each case's wall time and peak
# memory, as a Markdown table (bench/README.md, "Malformed files"), against the targets: every
# case under 1 s (CPU time of the keypose process) and 100 MB.
#   bench/malformed_bench.sh [BUILD_DIR] > table.md
set -euo pipefail
cd "$(dirname "$0")/.."
build=${1:-build}
cmake --build "$build" --target malformed_corpus keypose >&2
dir=$(mktemp -d /tmp/kp_malformed_bench.XXXXXX)
trap 'rm -rf "$dir"' EXIT
status=0
"$build/bin/malformed_corpus" report "$dir/corpus" "$build/bin/keypose" >"$dir/table.md" || status=$?
cat "$dir/table.md"
# Columns: | # | group | case | expected | exit | CPU (s) | wall (s) | peak (MB) | stderr |
# The time target is on CPU time: on a machine shared with other builds the wall clock measures
# the others as well.
awk -F' [|] ' '/^\| [0-9]/ { if ($6 + 0 >= 1.0 || $8 + 0 >= 100.0) { over++; print "over the target: " $3 > "/dev/stderr" } }
  END { if (over) { print over " cases over 1 s or 100 MB" > "/dev/stderr"; exit 1 } }' "$dir/table.md" || status=1
exit $status
