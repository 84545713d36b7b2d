#!/usr/bin/env bash
# The scans-alone figures of docs/tinyslam.md: every simulated world, the bundled Intel logs and the
# ROS 1 TurtleBot3 bag through `ddslam run`, with the data's odometry and with it withheld
# (--no-odometry --no-imu: tinyslam.motion.source scans). Worlds: ATE rmse against the simulator's truth;
# Intel: the Kuemmerle relations' mean translation error; the bag (no truth): how far the loop's
# end is from its start (its own loop closes within 0.065 m).
#   tools/scans_alone_table.sh [OUT_DIR]     (default: a temporary directory, removed)
set -euo pipefail
repo_root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
# shellcheck source=tools/lib/run_table.sh
source "$repo_root/tools/lib/run_table.sh"
# The figure a run's metrics.json gives for its kind of data.
figure() {
  local metrics="$1" kind="$2"
  case "$kind" in
    ate) grep -o '"ate": {[^}]*' "$metrics" | grep -o '"rmse_m": [0-9.]*' | awk '{printf "%.3f m", $2}' ;;
    relations) grep -o '"relations": {[^}]*' "$metrics" | grep -o '"translation_m": [0-9.]*' | awk '{printf "%.3f m", $2}' ;;
    loop) awk 'NR == 1 { x = $2; y = $3 } { lx = $2; ly = $3 } END { printf "%.3f m", sqrt((lx - x)^2 + (ly - y)^2) }' \
            "$(dirname "$metrics")/trajectory.tum" ;;
  esac
}
echo "| data | with odometry | scans alone | ratio | figure |"
echo "|---|---|---|---|---|"
while read -r name path kind extra; do
  row="| $name"
  values=()
  for mode in odometry alone; do
    flags=()
    [ "$mode" = alone ] && flags+=(--no-odometry --no-imu)
    [ -n "$extra" ] && flags+=($extra)
    dir="$out/$name-$mode"
    if "$ddslam" run "$repo_root/$path" --out "$dir" "${flags[@]}" > "$dir.log" 2>&1; then
      values+=("$(figure "$dir/metrics.json" "$kind")")
    else
      values+=("failed (see $dir.log)")
    fi
  done
  ratio="$(echo "${values[0]} ${values[1]}" | awk '$1 > 0 && $3 > 0 { printf "%.2f", $3 / $1 }')"
  case "$kind" in ate) what="ATE rmse" ;; relations) what="relations, translation" ;; loop) what="loop end to start" ;; esac
  echo "$row | ${values[0]} | ${values[1]} | ${ratio:--} | $what |"
done <<'DATA'
room config/sim/room.yaml ate
block config/sim/block.yaml ate
fast_turns config/sim/fast_turns.yaml ate
round_room config/sim/round_room.yaml ate
ring_corridor config/sim/ring_corridor.yaml ate
corridor config/sim/corridor.yaml ate
intel_910_scans tests/data/carmen/intel.clf.gz relations
intel-full tests/data/carmen/intel-full.clf.gz relations
turtlebot3_ros1_bag tests/data/ros1/fuse_turtlebot3_sim.bag loop --laser-mount -0.032,0,0
DATA
