#!/usr/bin/env bash
# Soak: the live graph (bringup/replay.yaml: lidar_ingest, odometry, aruco, tinyslam, map_server and
# the replay as the drivers) on the simulated room with 1081-beam scans at 40 Hz and odometry at
# 50 Hz, in real time, for MINUTES. Every 10 s it samples each process's resident memory (VmRSS) into
# CSV; at the end it prints, per process, RSS after the first minute and at the end and the growth
# per 10 minutes after the first minute (least squares over the samples), and the scans the replay
# sent against those the SLAM backend processed.
#   tools/soak.sh [--minutes N] [--vendor V] [--check] [--csv FILE]   (default 30 minutes, cyclonedds)
# --check: exit 1 unless every process stays alive, the backend processed at least 99 % of the scans
# sent (sensor QoS may drop a few by design; the rest must not be lost), and lidar_ingest, odometry
# and aruco grow by at most 1 MB per 10 minutes after the first minute. The holders are reported,
# not checked: the replay holds the dataset, map_server the served map (sampled too, from /map), and
# tinyslam the map and its whole trajectory (every scan's pose, which it republishes on /trajectory).
set -euo pipefail
repo_root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
minutes=30
vendor=cyclonedds
check=0
csv=""
while (($#)); do
  case "$1" in
    --minutes) minutes="$2"; shift 2 ;;
    --vendor) vendor="$2"; shift 2 ;;
    --check) check=1; shift ;;
    --csv) csv="$2"; shift 2 ;;
    -h|--help) sed -n '2,13p' "${BASH_SOURCE[0]}"; exit 0 ;;
    *) echo "soak.sh: unknown argument '$1'" >&2; exit 2 ;;
  esac
done
"$repo_root/tools/setup.sh"
bin="${DDSLAM_BUILD_DIR:-$repo_root/build}/bin"
domain="${DDSLAM_DOMAIN_ID:-216}"
export DDSLAM_DDS_DISCOVERY="${DDSLAM_DDS_DISCOVERY:-localhost}"  # measured on this host's loopback only
work="$(mktemp -d)"
launch=""
map_probe=""
# Under set -e a failing command in an EXIT trap becomes the script's exit status: every step may fail.
cleanup() {
  [[ -n "$launch" ]] && { kill -INT "$launch" 2>/dev/null || true; }
  [[ -n "$map_probe" ]] && { kill "$map_probe" 2>/dev/null || true; }
  wait 2>/dev/null || true
  rm -rf "$work"
}
trap cleanup EXIT
duration=$((minutes * 60 + 5))
sed -e "s/duration_s: 150.0/duration_s: $duration/" -e 's/odometry_rate_hz: 20.0/odometry_rate_hz: 50.0/' \
    -e 's/scan_rate_hz: 5.0/scan_rate_hz: 40.0/' -e 's/beams: 360/beams: 1081/' -e 's/fov_rad: 6.2657/fov_rad: 4.7124/' \
    "$repo_root/config/sim/room.yaml" > "$work/world.yaml"
grep -q "duration_s: $duration" "$work/world.yaml" || { echo "soak.sh: config/sim/room.yaml changed shape" >&2; exit 1; }
"$bin/ddslam" launch "$repo_root/bringup/replay.yaml" --set dataset="$work/world.yaml" --set domain_id="$domain" \
  --set vendor="$vendor" > "$work/launch.log" 2>&1 & launch=$!
names=(lidar_ingest odometry aruco slam map_server replay)
for _ in $(seq 1 300); do
  [[ $(grep -c 'started (pid' "$work/launch.log" || true) -ge ${#names[@]} ]] && break
  sleep 0.1
done
declare -A pid
while read -r name p; do pid[$name]=$p; done < <(sed -n 's/^\[\([a-z_]*\)\] started (pid \([0-9]*\)).*/\1 \2/p' "$work/launch.log")
for name in "${names[@]}"; do
  [[ -n "${pid[$name]:-}" ]] || { echo "soak.sh: $name did not start:" >&2; cat "$work/launch.log" >&2; exit 1; }
done
"$bin/ddslam" topic hz /map --set dds.domain_id="$domain" --set dds.vendor="$vendor" > "$work/map_hz.txt" 2>&1 &
map_probe=$!
map_bytes() { sed -n 's/.*size: mean [0-9]* B min [0-9]* B max \([0-9]*\) B.*/\1/p' "$work/map_hz.txt" | tail -1; }
rss_kb() { awk '/^VmRSS:/ {print $2}' "/proc/$1/status" 2>/dev/null || echo 0; }
out="${csv:-$work/rss.csv}"
echo "t_s,$(IFS=,; echo "${names[*]}"),map_kb" > "$out"
start=$(date +%s)
alive=1
echo "soak.sh: $minutes min of the live graph at 40 Hz on $vendor (RSS every 10 s into $out)"
while (( $(date +%s) - start < minutes * 60 )); do
  t=$(( $(date +%s) - start ))
  row="$t"
  for name in "${names[@]}"; do
    kb=$(rss_kb "${pid[$name]}")
    [[ "$kb" == 0 ]] && { echo "soak.sh: $name (pid ${pid[$name]}) is gone at $t s" >&2; alive=0; }
    row+=",$kb"
  done
  mb="$(map_bytes)"
  row+=",$(( ${mb:-0} / 1024 ))"
  echo "$row" >> "$out"
  ((alive)) || break
  sleep 10
done
# The replay ends with its data (5 s after MINUTES); then the graph is stopped and reports.
while kill -0 "${pid[replay]}" 2>/dev/null && ((alive)); do sleep 1; done
kill -INT $launch; wait $launch || true
launch=""
kill "$map_probe" 2>/dev/null || true
map_probe=""
sent=$(sed -n 's/.*\[replay\].*sent \/scan_raw \([0-9]*\).*/\1/p' "$work/launch.log" | tail -1)
processed=$(sed -n 's/.*\[slam\].*processed \([0-9]*\) scans.*/\1/p' "$work/launch.log" | tail -1)
awk -F, -v names="$(IFS=,; echo "${names[*]}"),map" -v check="$check" -v sent="${sent:-0}" \
    -v processed="${processed:-0}" -v alive="$alive" '
  NR == 1 { next }
  { t[NR] = $1; for (i = 2; i <= NF; ++i) v[NR, i] = $i; rows = NR; columns = NF }
  # Least-squares growth of column i over the samples after the first minute, in MB per 10 minutes.
  function growth(i,    r, x, y, sx, sy, sxx, sxy, m) {
    sx = sy = sxx = sxy = m = 0
    for (r = 2; r <= rows; ++r) {
      if (t[r] < 60) continue
      x = t[r]; y = v[r, i] / 1024.0; sx += x; sy += y; sxx += x * x; sxy += x * y; ++m
    }
    return (m > 1 && m * sxx - sx * sx != 0) ? (m * sxy - sx * sy) / (m * sxx - sx * sx) * 600 : 0
  }
  function at60(i,    r) { for (r = 2; r <= rows; ++r) if (t[r] >= 60) return v[r, i]; return v[rows, i] }
  END {
    n = split(names, name, ",")
    map_growth = growth(columns)
    printf "%-13s %12s %12s %16s %10s\n", "process", "RSS@60s MB", "RSS end MB", "growth MB/10min", "allowed"
    bad = 0
    for (i = 2; i < columns; ++i) {
      label = name[i - 1]
      slope = growth(i)
      holder = label == "replay" || label == "slam" || label == "map_server"
      note = label == "replay" ? " (holds the dataset)" : label == "slam" ? " (holds the map and the trajectory)" \
             : label == "map_server" ? " (holds the map)" : ""
      printf "%-13s %12.1f %12.1f %16.2f %10s%s\n", label, at60(i) / 1024.0, v[rows, i] / 1024.0, slope,
             holder ? "-" : "1.00", note
      if (!holder && slope > 1.0) bad = 1
    }
    printf "served map: %.2f MB at 60 s, %.2f MB at the end (%.2f MB/10min)\n", at60(columns) / 1024.0,
           v[rows, columns] / 1024.0, map_growth
    ratio = sent > 0 ? processed / sent : 0
    printf "scans: replay sent %d, the backend processed %d (%.2f %%)\n", sent, processed, 100 * ratio
    if (!alive) bad = 1
    if (ratio < 0.99) bad = 1
    printf "verdict: %s\n", bad ? "FAIL" : "ok"
    exit (check && bad) ? 1 : 0
  }' "$out"
