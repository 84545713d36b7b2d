#!/usr/bin/env bash
# The aruco detector's speed: frames per second at 640x480 with 0, 1 and 6 markers against plain
# cv::aruco::detectMarkers with OpenCV's default parameters in the same run (medians of 5, and
# their ratios), on one core (OpenCV's own threads off) and on every core; then the image stamp ->
# /landmarks latency through DDS: the tutorial photo at 30 Hz to a running aruco process.
#   tools/bench_aruco.sh [DURATION_S]     (default 20 s of frames for the latency)
set -euo pipefail
repo_root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
"$repo_root/tools/setup.sh"
bin="${DDSLAM_BUILD_DIR:-$repo_root/build}/bin"
duration="${1:-20}"
domain="${DDSLAM_DOMAIN_ID:-216}"
export DDSLAM_SOURCE_DIR="$repo_root"
for threads in 1 -1; do
  echo "== OpenCV threads: $([[ $threads == 1 ]] && echo 'one (one core)' || echo 'default (every core)')"
  "$bin/aruco_detect_bench" --opencv-threads=$threads --benchmark_repetitions=5 \
    --benchmark_report_aggregates_only=true --benchmark_format=csv 2>/dev/null |
    awk -F, '/_median"/ { split($1, n, "/"); gsub(/"/, "", n[1]); t[n[1] "/" n[2]] = $3; print n[1] "/" n[2] ": " $3 " ms" }
             END { for (m in t) if (m ~ /^DdslamDetector/) { split(m, k, "/"); b = t["PlainDetectMarkers/" k[2]];
                     if (b > 0) printf "  %s markers: ddslam %.2fx faster than plain detectMarkers\n", k[2], b / t[m] } }'
done
echo "== image stamp -> /landmarks latency (photo, 6 markers, 30 Hz, cyclonedds, localhost)"
"$bin/aruco" --config "$repo_root/config/aruco.yaml" --set aruco.marker_size_m=0.05 --set dds.domain_id="$domain" \
  --set dds.discovery=localhost > /dev/null 2>&1 & detector=$!
trap 'kill $detector 2>/dev/null || true' EXIT
"$bin/ddslam_bench_aruco_latency" --photo "$repo_root/tests/data/aruco/singlemarkersoriginal.jpg" \
  --duration-s "$duration" --set dds.domain_id="$domain" --set dds.discovery=localhost
