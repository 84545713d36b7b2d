#!/usr/bin/env bash
# Round-trip latency of a 1081-beam LaserScan between two processes, for the project's transport
# and for each vendor's raw API in the same run, in every vendor direction.
#   tools/bench_transport.sh [SAMPLES]      (default 2000; builds first through setup.sh)
set -euo pipefail
repo_root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
"$repo_root/tools/setup.sh"
bin="${DDSLAM_BUILD_DIR:-$repo_root/build}/bin/ddslam_bench_roundtrip"
samples="${1:-2000}"
domain=200

run() {  # impl ping_vendor pong_vendor -> "median p99"
  local impl=$1 ping=$2 pong=$3
  domain=$((domain + 1))
  "$bin" pong "$impl" "$pong" "$domain" "$samples" >/dev/null &
  local pong_pid=$!
  local out
  out=$("$bin" ping "$impl" "$ping" "$domain" "$samples")
  wait "$pong_pid"
  awk '{print $2, $4}' <<<"$out"
}

printf '%-24s %12s %12s %12s %12s %8s\n' "direction (ping -> pong)" "raw med us" "raw p99 us" "ddslam med" "ddslam p99" "ratio"
for pair in "cyclonedds cyclonedds" "fastdds fastdds" "fastdds cyclonedds" "cyclonedds fastdds"; do
  set -- $pair
  read -r raw_med raw_p99 <<<"$(run raw "$1" "$2")"
  read -r our_med our_p99 <<<"$(run ddslam "$1" "$2")"
  ratio=$(awk -v a="$our_med" -v b="$raw_med" 'BEGIN{printf "%.2f", a/b}')
  printf '%-24s %12s %12s %12s %12s %8s\n' "$1 -> $2" "$raw_med" "$raw_p99" "$our_med" "$our_p99" "$ratio"
done
