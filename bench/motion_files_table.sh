#!/usr/bin/env bash
# Every motion file of ../shared/data through the command line (bench/README.md, "Motion files"):
# does it open, does the name tables' mapping give the whole body, a part of it or nothing, and
# is it analysed, as it is and with the mapping `keypose mapping` suggests.
#
#   bench/motion_files_table.sh [BUILD_DIR] [DATA_DIR]
set -uo pipefail
build=${1:-build}
data=${2:-$(dirname "$0")/../../shared/data}
kp=$build/bin/keypose
work=$(mktemp -d "${TMPDIR:-/tmp}/kp-motion-table.XXXXXX")
trap 'rm -rf "$work"' EXIT

echo "| file | opens | mapped by the name tables | analysed as it is | with \`keypose mapping\` |"
echo "| --- | --- | --- | --- | --- |"
find "$data" \( -name '*.c3d' -o -name '*.bvh' -o -name '*.amc' -o -name '*.csv' -o -name '*.tsv' \) |
  sort | while read -r f; do
    rel=${f#"$data"/}
    opens=yes mapped=whole analysed=yes suggested=-
    if "$kp" analyze --motion "$f" --out "$work/a.json" 2>"$work/err"; then
      grep -q missing_rule_inputs "$work/a.json" && mapped="part ($(python3 -c "import json,sys; print(', '.join(json.load(open(sys.argv[1]))['missing_rule_inputs']))" "$work/a.json" 2>/dev/null) missing)"
    else
      analysed=no
      if grep -q "cannot find" "$work/err"; then mapped=no; else opens="no: $(head -c 90 "$work/err")"; mapped=-; fi
    fi
    if [[ $analysed == no && $mapped == no ]]; then
      "$kp" mapping --motion "$f" --out "$work/m.json" 2>/dev/null
      if "$kp" analyze --motion "$f" --mapping "$work/m.json" --out "$work/b.json" 2>/dev/null; then
        suggested=analysed
        grep -q missing_rule_inputs "$work/b.json" && suggested="analysed (part of the body)"
      else
        suggested=no
      fi
    fi
    echo "| $rel | $opens | $mapped | $analysed | $suggested |"
  done
