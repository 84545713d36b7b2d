#!/usr/bin/env bash
# Live graph at 40 Hz: the simulated world (config/sim/room.yaml) with 1081-beam scans at 40 Hz and
# odometry at 50 Hz, replayed in real time through bringup/replay.yaml (lidar_ingest, odometry,
# tinyslam, map_server, as on a robot). Prints the scan (/scan_raw) -> /pose latency percentiles
# (ddslam_bench_live_latency) and each process's CPU use over the run (from /proc: user + system
# time over wall time; 100 % = one core).
#   tools/bench_live.sh [DURATION_S]     (default 60 s of data)
set -euo pipefail
repo_root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
"$repo_root/tools/setup.sh"
bin="${DDSLAM_BUILD_DIR:-$repo_root/build}/bin"
duration="${1:-60}"
domain="${DDSLAM_DOMAIN_ID:-215}"
export DDSLAM_DDS_DISCOVERY="${DDSLAM_DDS_DISCOVERY:-localhost}"  # measured on this host's loopback only
work="$(mktemp -d)"
trap 'kill $launch $probe 2>/dev/null || true; rm -rf "$work"' EXIT
sed -e "s/duration_s: 150.0/duration_s: $duration/" -e 's/odometry_rate_hz: 20.0/odometry_rate_hz: 50.0/' \
    -e 's/scan_rate_hz: 5.0/scan_rate_hz: 40.0/' -e 's/beams: 360/beams: 1081/' -e 's/fov_rad: 6.2657/fov_rad: 4.7124/' \
    "$repo_root/config/sim/room.yaml" > "$work/world.yaml"
"$bin/ddslam_bench_live_latency" --set dds.domain_id="$domain" > "$work/latency.txt" 2>&1 & probe=$!
"$bin/ddslam" launch "$repo_root/bringup/replay.yaml" --set dataset="$work/world.yaml" --set domain_id="$domain" \
  > "$work/launch.log" 2>&1 & launch=$!
# The processes' pids, once all five have started.
for _ in $(seq 1 100); do
  [[ $(grep -c 'started (pid' "$work/launch.log" || true) -ge 5 ]] && break
  sleep 0.1
done
declare -A pid
while read -r name p; do pid[$name]=$p; done < <(sed -n 's/^\[\([a-z_]*\)\] started (pid \([0-9]*\)).*/\1 \2/p' "$work/launch.log")
ticks() { awk '{print $14 + $15}' "/proc/$1/stat" 2>/dev/null || echo 0; }
declare -A before
for name in "${!pid[@]}"; do before[$name]=$(ticks "${pid[$name]}"); done
start=$(date +%s.%N)
# The replay leaves when the data ends; the rest keep running.
while grep -q . <(ps -o pid= -p "${pid[replay]}" 2>/dev/null); do sleep 0.5; done
end=$(date +%s.%N)
hz=$(getconf CLK_TCK)
total=0
for name in lidar_ingest odometry slam map_server replay; do
  used=$(( $(ticks "${pid[$name]}") - ${before[$name]} ))
  [[ $name == replay ]] && used=0  # gone: its time is not readable after exit
  total=$((total + used))
  awk -v n="$name" -v u="$used" -v hz="$hz" -v s="$start" -v e="$end" \
    'BEGIN { if (n != "replay") printf "%-13s CPU %5.1f %%\n", n, 100 * u / hz / (e - s) }'
done
awk -v u="$total" -v hz="$hz" -v s="$start" -v e="$end" 'BEGIN { printf "graph (without the replay) CPU %5.1f %% of one core over %.1f s\n", 100 * u / hz / (e - s), e - s }'
kill -INT $probe; wait $probe || true
kill -INT $launch; wait $launch || true
cat "$work/latency.txt" | grep 'latency'
grep -h 'processed' "$work/launch.log" | sed 's/^/  /'
