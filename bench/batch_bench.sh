#!/usr/bin/env bash
# Batch throughput (bench/README.md, "Batch"): N generated performances of S seconds analysed by
# `keypose batch` against `keypose analyze` on each one after the other, with the peak memory of
# each way (GNU time's maximum resident set size).
#
#   bench/batch_bench.sh [BUILD_DIR] [N] [SECONDS] [JOBS]     defaults: build 100 120 (the cores)
set -euo pipefail
build=${1:-build}
count=${2:-100}
seconds=${3:-120}
jobs=${4:-$(nproc)}
kp=$build/bin/keypose
work=$(mktemp -d "${TMPDIR:-/tmp}/kp-batch-bench.XXXXXX")
trap 'rm -rf "$work"' EXIT

mkdir -p "$work/in"
for ((i = 1; i <= count; i++)); do
  "$kp" synth --out "$work/gen" --seed $((5000 + i)) --duration "$seconds" --format c3d --quiet
  mv "$work/gen/music.wav" "$work/in/p$i.wav"
  mv "$work/gen/motion.c3d" "$work/in/p$i.c3d"
done

measure() {  # prints "wall_s peak_MB" of the command
  /usr/bin/time -f "%e %M" -o "$work/time" "$@" >/dev/null 2>&1 || true
  read -r wall kb <"$work/time"
  echo "$wall $((kb / 1024))"
}

read -r one_wall one_peak < <(measure bash -c "
  for ((i = 1; i <= $count; i++)); do
    '$kp' analyze --audio '$work/in/p'\$i.wav --motion '$work/in/p'\$i.c3d --out '$work/one.json'
  done")
read -r batch_wall batch_peak < <(measure "$kp" batch --in "$work/in" --out "$work/out" --jobs "$jobs")
read -r again_wall _ < <(measure "$kp" batch --in "$work/in" --out "$work/out" --jobs "$jobs")

echo "| way | performances | wall (s) | files/s | peak (MB) |"
echo "| --- | --- | --- | --- | --- |"
awk -v n="$count" -v w="$one_wall" -v p="$one_peak" \
  'BEGIN { printf "| analyze, one after the other | %d | %.1f | %.2f | %d (largest one) |\n", n, w, n / w, p }'
awk -v n="$count" -v w="$batch_wall" -v p="$batch_peak" -v j="$jobs" \
  'BEGIN { printf "| batch --jobs %d | %d | %.1f | %.2f | %d |\n", j, n, w, n / w, p }'
awk -v n="$count" -v w="$again_wall" \
  'BEGIN { printf "| batch again (all up to date) | %d | %.1f | %.0f | - |\n", n, w, n / w }'
