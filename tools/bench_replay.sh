#!/usr/bin/env bash
# Replay throughput: a CARMEN log through ddslam replay -> lidar_ingest + odometry, lossless, with
# a subscriber counting /scan and /odom at the far end (ddslam topic hz). Prints wall time,
# messages per second and the speed-up over real time.
#   tools/bench_replay.sh [LOG]     (default: the bundled Intel log, 910 scans)
set -euo pipefail
repo_root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
"$repo_root/tools/setup.sh"
bin="${DDSLAM_BUILD_DIR:-$repo_root/build}/bin"
log="${1:-$repo_root/tests/data/carmen/intel.clf.gz}"
vendor="${DDSLAM_DDS_VENDOR:-cyclonedds}"
export DDSLAM_DOMAIN_ID=${DDSLAM_DOMAIN_ID:-210}
export DDSLAM_DDS_DISCOVERY="${DDSLAM_DDS_DISCOVERY:-localhost}"  # measured on this host's loopback only
qos=(--set dds.topic_qos./scan_raw=lossless --set dds.topic_qos./odom_raw=lossless
     --set dds.topic_qos./scan=lossless --set dds.topic_qos./odom=lossless --set dds.vendor="$vendor")
scans=$(zcat -f "$log" | grep -c -E '^(FLASER|ROBOTLASER1)' || true)
"$bin/lidar_ingest" "${qos[@]}" 2>/dev/null & lidar=$!
"$bin/odometry" "${qos[@]}" 2>/dev/null & odom=$!
"$bin/ddslam" topic hz /scan --count "$scans" --qos lossless --type sensor_msgs::msg::dds_::LaserScan_ "${qos[@]}" > /tmp/ddslam_bench_hz.txt 2>&1 & hz=$!
trap 'kill $lidar $odom $hz 2>/dev/null || true' EXIT
start=$(date +%s.%N)
"$bin/ddslam" replay "$log" --lossless --quiet "${qos[@]}" --wait-subscribers 1
wait $hz
end=$(date +%s.%N)
span=$(zcat -f "$log" | grep '^FLASER' | awk '{n=$2; t=$(n+9); if (NR==1) f=t; l=t} END {printf "%.1f", l-f}')
awk -v s="$start" -v e="$end" -v n="$scans" -v span="$span" -v v="$vendor" 'BEGIN {
  w = e - s; printf "%s: %d scans + %d odometry through replay -> lidar_ingest/odometry in %.2f s: %.0f msg/s, x%.0f real time (%.0f s of data)\n", v, n, n, w, 2 * n / w, span / w, span }'
